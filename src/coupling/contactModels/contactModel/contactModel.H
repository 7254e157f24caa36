/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::contactModel

Description
    The normal (and matching tangential) contact law of one material pair,
    chosen by the word 'contactModel' of its entry in the interactions
    dictionary of constant/demProperties (HertzMindlin by default); the law
    reads its own keywords from that entry:

    \verbatim
    interactions
    {
        sand-steel
        {
            restitution     0.5;
            friction        0.3;
            contactModel    linear;     // HertzMindlin (default) | linear
            stiffness       1e5;        // [N/m], linear only
            stiffnessRatio  0.2857;     // k_t/k_n, linear only (default 2/7)
        }
    }
    \endverbatim

    The model only fills the pair's dem::PairProperties once, when the case
    is read; the engine's contact loops then branch on the law of the pair
    (src/dem/ContactLaws.hpp), with no virtual call per contact.

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "wordList.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

#include "dem/Materials.hpp"

namespace Foam
{

class contactModel
{
protected:

    //- The pair's entry of the interactions dictionary
    const dictionary& dict_;

public:

    //- Runtime type information
    TypeName("contactModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactModel,
        dictionary,
        (const dictionary& pairDict),
        (pairDict)
    );

    //- pairDict: the pair's entry (it must outlive the model)
    explicit contactModel(const dictionary& pairDict);

    virtual ~contactModel() = default;

    //- The law named `name`, reading its keywords from pairDict. A misspelt
    //  name: FatalIOError naming the file, the keyword 'contactModel' and
    //  the list of available laws.
    static autoPtr<contactModel> New
    (
        const word& name,
        const dictionary& pairDict
    );

    //- The keywords of the pair's entry the law reads (for the keyword check)
    virtual wordList keywords() const { return wordList(); }

    //- Set the law and its coefficients in p, read (and range-checked) from
    //  the pair's entry
    virtual void set(dem::PairProperties& p) const = 0;
};

} // End namespace Foam

#endif
