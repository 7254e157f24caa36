/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "fixedValue.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(fixedValue, 0);
    addToRunTimeSelectionTable(sizeDistribution, fixedValue, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::FixedValue Foam::sizeDistributions::fixedValue::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"value"});
    const scalar value = cd::getScalar(coeffs, "value", cd::positive());
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::FixedValue(value); }
    );
}


Foam::sizeDistributions::fixedValue::fixedValue(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::FixedValue>(coeffs, read(coeffs))
{}
