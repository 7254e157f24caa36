/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "Beetstra.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(Beetstra, 0);
    addToRunTimeSelectionTable(dragModel, Beetstra, dictionary);
}
}


Foam::dragModels::Beetstra::Beetstra(const dictionary& coeffs)
:
    dragModel(coeffs)
{
    checkNoCoefficients(coeffs, typeName);
}


Foam::scalar Foam::dragModels::Beetstra::K
(
    const fluid::DragInput& in,
    scalar dMean
) const
{
    // dMean <= 0 (no mean known) gives the monodisperse law
    return fluid::beetstraPolydisperseCoefficient(in, dMean);
}
