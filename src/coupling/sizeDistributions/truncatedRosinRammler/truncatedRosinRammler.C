/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "truncatedRosinRammler.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(truncatedRosinRammler, 0);
    addToRunTimeSelectionTable(sizeDistribution, truncatedRosinRammler, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::TruncatedRosinRammler Foam::sizeDistributions::truncatedRosinRammler::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"d", "n", "minValue", "maxValue"});
    const scalar d = cd::getScalar(coeffs, "d", cd::positive());
    const scalar n = cd::getScalar(coeffs, "n", cd::positive());
    scalar lo, hi;
    sizeDistributions::readWindow(coeffs, lo, hi);
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::TruncatedRosinRammler(d, n, lo, hi); }
    );
}


Foam::sizeDistributions::truncatedRosinRammler::truncatedRosinRammler(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::TruncatedRosinRammler>(coeffs, read(coeffs))
{}
