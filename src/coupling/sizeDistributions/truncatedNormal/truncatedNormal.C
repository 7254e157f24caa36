/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "truncatedNormal.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(truncatedNormal, 0);
    addToRunTimeSelectionTable(sizeDistribution, truncatedNormal, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::TruncatedNormal Foam::sizeDistributions::truncatedNormal::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"expectation", "standardDeviation", "minValue", "maxValue"});
    const scalar mu = cd::getScalar(coeffs, "expectation", cd::positive());
    const scalar sigma =
        cd::getScalar(coeffs, "standardDeviation", cd::nonNegative());
    scalar lo, hi;
    sizeDistributions::readWindow(coeffs, lo, hi);
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::TruncatedNormal(mu, sigma, lo, hi); }
    );
}


Foam::sizeDistributions::truncatedNormal::truncatedNormal(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::TruncatedNormal>(coeffs, read(coeffs))
{}
