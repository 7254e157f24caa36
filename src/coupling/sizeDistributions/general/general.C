/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "general.H"
#include "checkedDictionary.H"
#include "addToRunTimeSelectionTable.H"
#include "Tuple2.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(general, 0);
    addToRunTimeSelectionTable(sizeDistribution, general, dictionary);
}
}

namespace cd = Foam::checkedDictionary;


::sizes::General Foam::sizeDistributions::general::read
(
    const dictionary& coeffs
)
{
    cd::checkKeywords(coeffs, {"distribution"});
    const List<Tuple2<scalar, scalar>> table
    (
        coeffs.get<List<Tuple2<scalar, scalar>>>("distribution")
    );
    std::vector<std::pair<double, double>> xy;
    for (const auto& p : table)
    {
        xy.emplace_back(p.first(), p.second());
    }
    return sizeDistributions::construct
    (
        coeffs, [&]{ return sizes::General(xy); }
    );
}


Foam::sizeDistributions::general::general(const dictionary& coeffs)
:
    sizeDistributionLaw<sizes::General>(coeffs, read(coeffs))
{}
