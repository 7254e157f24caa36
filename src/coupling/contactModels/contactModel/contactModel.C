/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "checkedDictionary.H"

namespace Foam
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}


Foam::contactModel::contactModel(const dictionary& pairDict)
:
    dict_(pairDict)
{}


Foam::autoPtr<Foam::contactModel> Foam::contactModel::New
(
    const word& name,
    const dictionary& pairDict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        checkedDictionary::unknownWord
        (
            pairDict, "contactModel", name,
            dictionaryConstructorTablePtr_->sortedToc()
        );
    }
    return cstrIter()(pairDict);
}
