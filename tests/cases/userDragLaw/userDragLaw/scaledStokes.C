/*---------------------------------------------------------------------------*\
    A drag law of a user library (case test userDragLaw).
\*---------------------------------------------------------------------------*/

#include "scaledStokes.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(scaledStokes, 0);
    addToRunTimeSelectionTable(dragModel, scaledStokes, dictionary);
}
}

namespace cd = Foam::checkedDictionary;

namespace
{

Foam::scalar readFactor(const Foam::dictionary& coeffs)
{
    cd::checkKeywords(coeffs, {"factor"});
    return cd::getScalar(coeffs, "factor", cd::positive());
}

}


Foam::dragModels::scaledStokes::scaledStokes(const dictionary& coeffs)
:
    dragModel(coeffs),
    factor_(readFactor(coeffs))
{}


Foam::scalar Foam::dragModels::scaledStokes::K
(
    const fluid::DragInput& in,
    scalar
) const
{
    return factor_*3*constant::mathematical::pi*in.muF*in.d;
}
