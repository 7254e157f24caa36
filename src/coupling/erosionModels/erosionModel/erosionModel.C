/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "erosionModel.H"
#include "checkedDictionary.H"

namespace Foam
{
    defineTypeNameAndDebug(erosionModel, 0);
    defineRunTimeSelectionTable(erosionModel, dictionary);
}


void Foam::erosionModel::checkNoCoefficients
(
    const dictionary& coeffs,
    const word& name
)
{
    if (!coeffs.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "The erosion model " << name << " has no coefficients, but "
            << coeffs.name() << " holds '" << coeffs.toc().first() << "'"
            << nl << "    remove the entry " << name << " of the erosion"
            << " dictionary" << nl << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::erosionModel> Foam::erosionModel::New
(
    const word& name,
    const dictionary& erosionDict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        checkedDictionary::unknownWord
        (
            erosionDict, "erosion model", name,
            dictionaryConstructorTablePtr_->sortedToc()
        );
    }
    return cstrIter()(erosionDict.subOrEmptyDict(name));
}


// ************************************************************************* //
