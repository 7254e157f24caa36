/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "Finnie.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace erosionModels
{
    defineTypeNameAndDebug(Finnie, 0);
    addToRunTimeSelectionTable(erosionModel, Finnie, dictionary);
}
}


Foam::erosionModels::Finnie::Finnie(const dictionary& coeffs)
:
    erosionModel(coeffs)
{
    checkNoCoefficients(coeffs, typeName);
}


void Foam::erosionModels::Finnie::enable(::erosion::Models& models) const
{
    models.finnie = true;
}


// ************************************************************************* //
