/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "SIEM.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace erosionModels
{
    defineTypeNameAndDebug(SIEM, 0);
    addToRunTimeSelectionTable(erosionModel, SIEM, dictionary);
}
}


Foam::erosionModels::SIEM::SIEM(const dictionary& coeffs)
:
    erosionModel(coeffs)
{
    checkNoCoefficients(coeffs, typeName);
}


void Foam::erosionModels::SIEM::enable(::erosion::Models& models) const
{
    models.siem = true;
}


// ************************************************************************* //
