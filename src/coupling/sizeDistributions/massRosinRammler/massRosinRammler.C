/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "massRosinRammler.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(massRosinRammler, 0);
    addToRunTimeSelectionTable(sizeDistribution, massRosinRammler, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::MassRosinRammler Foam::sizeDistributions::massRosinRammler::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"minValue", "maxValue", "d", "n"});
    scalar lo, hi;
    sizeDistributions::readWindow(coeffs, lo, hi);
    const scalar d = cd::getScalar(coeffs, "d", cd::positive());
    const scalar n = cd::getScalar(coeffs, "n", cd::positive());
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::MassRosinRammler(lo, hi, d, n); }
    );
}


Foam::sizeDistributions::massRosinRammler::massRosinRammler(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::MassRosinRammler>(coeffs, read(coeffs))
{}
