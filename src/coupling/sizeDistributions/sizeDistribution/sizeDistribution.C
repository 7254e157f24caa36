/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "sizeDistribution.H"
#include "checkedDictionary.H"

namespace cd = Foam::checkedDictionary;

namespace Foam
{
    defineTypeNameAndDebug(sizeDistribution, 0);
    defineRunTimeSelectionTable(sizeDistribution, dictionary);
}


namespace
{

using namespace Foam;

//- The flat syntax (type fixed|normal|RosinRammler with its keywords beside
//  it), checked with the keywords and messages it always had, then turned
//  into the coefficients of fixedValue, truncatedNormal or
//  truncatedRosinRammler
dictionary flatToCoeffs(const dictionary& dict, word& model)
{
    const word type = dict.get<word>("type");
    dictionary coeffs;
    coeffs.name() = dict.name();

    if (type == "fixed")
    {
        cd::checkKeywords(dict, {"type", "d"});
        model = "fixedValue";
        coeffs.add("value", cd::getScalar(dict, "d", cd::positive()));
        return coeffs;
    }

    if (type == "normal")
    {
        cd::checkKeywords
        (
            dict, {"type", "d", "standardDeviation", "minDiameter", "maxDiameter"}
        );
        model = "truncatedNormal";
        coeffs.add("expectation", cd::getScalar(dict, "d", cd::positive()));
        coeffs.add
        (
            "standardDeviation",
            cd::getScalar(dict, "standardDeviation", cd::nonNegative())
        );
    }
    else
    {
        cd::checkKeywords(dict, {"type", "d", "n", "minDiameter", "maxDiameter"});
        model = "truncatedRosinRammler";
        coeffs.add("d", cd::getScalar(dict, "d", cd::positive()));
        coeffs.add("n", cd::getScalar(dict, "n", cd::positive()));
    }

    const scalar dMin = cd::getScalar(dict, "minDiameter", cd::positive());
    const scalar dMax = cd::getScalar(dict, "maxDiameter", cd::positive());
    if (dMax < dMin)
    {
        FatalIOErrorInFunction(dict)
            << "maxDiameter = " << dMax << " is below minDiameter = " << dMin
            << " in " << dict.name() << nl
            << "    allowed: minDiameter <= maxDiameter" << nl
            << exit(FatalIOError);
    }
    coeffs.add("minValue", dMin);
    coeffs.add("maxValue", dMax);
    return coeffs;
}

} // End anonymous namespace


Foam::sizeDistribution::sizeDistribution(const dictionary&)
{}


Foam::autoPtr<Foam::sizeDistribution> Foam::sizeDistribution::New
(
    const dictionary& dict
)
{
    const wordList flatNames({"fixed", "normal", "RosinRammler"});
    const word type = dict.get<word>("type", keyType::LITERAL);
    const word coeffsName = type + "Distribution";
    const auto& table = *dictionaryConstructorTablePtr_;

    if (dict.isDict(coeffsName, keyType::LITERAL))
    {
        cd::checkKeywords(dict, {"type", coeffsName});
        auto cstrIter = table.cfind(type);
        if (!cstrIter.found())
        {
            cd::unknownWord(dict, "type", type, table.sortedToc());
        }
        return cstrIter()(dict.subDict(coeffsName));
    }

    if (!flatNames.found(type))
    {
        if (table.found(type))
        {
            FatalIOErrorInFunction(dict)
                << "Missing sub-dictionary '" << coeffsName << "' in "
                << dict.name() << " (the coefficients of type " << type << ")"
                << nl << exit(FatalIOError);
        }
        wordList allowed(table.sortedToc());
        allowed.append("fixed");
        cd::unknownWord(dict, "type", type, allowed);
    }

    word model;
    const dictionary coeffs(flatToCoeffs(dict, model));
    return table.cfind(model)()(coeffs);
}


void Foam::sizeDistributions::readWindow
(
    const dictionary& coeffs,
    scalar& minValue,
    scalar& maxValue
)
{
    minValue = cd::getScalar(coeffs, "minValue", cd::positive());
    maxValue = cd::getScalar(coeffs, "maxValue", cd::positive());
    if (maxValue < minValue)
    {
        FatalIOErrorInFunction(coeffs)
            << "maxValue = " << maxValue << " is below minValue = " << minValue
            << " in " << coeffs.name() << nl
            << "    allowed: minValue <= maxValue" << nl
            << exit(FatalIOError);
    }
}
