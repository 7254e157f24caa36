/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "normal.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(normal, 0);
    addToRunTimeSelectionTable(sizeDistribution, normal, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::Normal Foam::sizeDistributions::normal::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"expectation", "variance", "minValue", "maxValue"});
    const scalar mu = cd::getScalar(coeffs, "expectation", cd::positive());
    const scalar w = cd::getScalar(coeffs, "variance", cd::positive());
    scalar lo, hi;
    sizeDistributions::readWindow(coeffs, lo, hi);
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::Normal(mu, w, lo, hi); }
    );
}


Foam::sizeDistributions::normal::normal(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::Normal>(coeffs, read(coeffs))
{}
