/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "linear.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(contactModel, linear, dictionary);
}
}


Foam::contactModels::linear::linear(const dictionary& pairDict)
:
    contactModel(pairDict)
{}


Foam::wordList Foam::contactModels::linear::keywords() const
{
    return wordList({"stiffness", "stiffnessRatio"});
}


void Foam::contactModels::linear::set(dem::PairProperties& p) const
{
    namespace cd = checkedDictionary;
    p.normal = dem::NormalLaw::LinearSpringDashpot;
    p.linearStiffness = cd::getScalar(dict_, "stiffness", cd::positive());
    p.linearStiffnessRatio =
        cd::getScalar(dict_, "stiffnessRatio", cd::positive(), 2.0/7.0);
}
