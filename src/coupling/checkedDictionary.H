/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Namespace
    Foam::checkedDictionary

Description
    Reading case dictionaries with the checks a user needs: every keyword of a
    dictionary must be one the solver knows (a misspelt keyword is not silently
    ignored), and every number must lie in its physical range. A violation stops
    the run with a FatalIOError that names the file, the line, the keyword, the
    value read and the allowed range or the allowed keywords.

\*---------------------------------------------------------------------------*/

#ifndef checkedDictionary_H
#define checkedDictionary_H

#include "dictionary.H"
#include "wordList.H"
#include "vector.H"
#include "Enum.H"

namespace Foam
{
namespace checkedDictionary
{

//- An interval of allowed values: [min, max], with open ends where asked
struct range
{
    scalar min;
    scalar max;
    bool minOpen;
    bool maxOpen;

    bool contains(const scalar x) const;
    //- "[0, 0.5)", "(0, inf)", ...
    string str() const;
};

range positive();                 //!< (0, inf)
range nonNegative();              //!< [0, inf)
range closed(scalar a, scalar b); //!< [a, b]
range open(scalar a, scalar b);   //!< (a, b)
range halfOpen(scalar a, scalar b); //!< [a, b)
range openClosed(scalar a, scalar b); //!< (a, b]

//- Stop when dict has a keyword outside allowed (lists the allowed ones)
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- A mandatory scalar within r
scalar getScalar(const dictionary& dict, const word& key, const range& r);

//- An optional scalar within r (the default is not checked)
scalar getScalar
(
    const dictionary& dict, const word& key, const range& r, scalar deflt
);

//- A mandatory label within [min, max]
label getLabel(const dictionary& dict, const word& key, label min, label max);

//- A word out of a list of choices
word getChoice(const dictionary& dict, const word& key, const wordList& choices);
word getChoice
(
    const dictionary& dict, const word& key, const wordList& choices,
    const word& deflt
);

//- An optional word of an Enum's names, as its enumerator (a wrong word
//  stops the run listing the names, as getChoice)
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict, const word& key, const Enum<EnumType>& names,
    EnumType deflt
)
{
    return names.get(getChoice(dict, key, names.names(), names[deflt]));
}

//- Stop on a word w of keyword key that is not among allowed (a misspelt
//  model name): names the file, the keyword, the word and the allowed words
void unknownWord
(
    const dictionary& dict, const word& key, const word& w,
    const wordList& allowed
);

//- The spelling of a keyword that dict holds, key or its alias (key when
//  neither, so that a missing entry is reported under key): both stop the
//  run naming the file and the two
word spelling(const dictionary& dict, const word& key, const word& alias);

//- A mandatory sub-dictionary (the error names it when it is missing)
const dictionary& subDict(const dictionary& dict, const word& key);

} // End namespace checkedDictionary
} // End namespace Foam

#endif
