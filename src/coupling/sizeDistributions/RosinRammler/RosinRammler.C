/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "RosinRammler.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(RosinRammler, 0);
    addToRunTimeSelectionTable(sizeDistribution, RosinRammler, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::RosinRammler Foam::sizeDistributions::RosinRammler::read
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
        coeffs, [&]{ return sizes::RosinRammler(lo, hi, d, n); }
    );
}


Foam::sizeDistributions::RosinRammler::RosinRammler(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::RosinRammler>(coeffs, read(coeffs))
{}
