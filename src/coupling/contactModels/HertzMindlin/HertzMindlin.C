/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "HertzMindlin.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(HertzMindlin, 0);
    addToRunTimeSelectionTable(contactModel, HertzMindlin, dictionary);
}
}


Foam::contactModels::HertzMindlin::HertzMindlin(const dictionary& pairDict)
:
    contactModel(pairDict)
{}


void Foam::contactModels::HertzMindlin::set(dem::PairProperties& p) const
{
    p.normal = dem::NormalLaw::HertzMindlin;
}
