/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "checkedDictionary.H"
#include "error.H"
#include "IOstreams.H"
#include "OStringStream.H"
#include "FlatOutput.H"

#include <cmath>

namespace Foam
{
namespace checkedDictionary
{

bool range::contains(const scalar x) const
{
    if (!std::isfinite(x)) return false;
    const bool lo = minOpen ? x > min : x >= min;
    const bool hi = maxOpen ? x < max : x <= max;
    return lo && hi;
}

static string number(const scalar x)
{
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    OStringStream os;
    os << x;
    return os.str();
}

string range::str() const
{
    return
        string(minOpen ? "(" : "[") + number(min) + ", " + number(max)
      + (maxOpen ? ")" : "]");
}

static constexpr scalar inf = std::numeric_limits<scalar>::infinity();

range positive() { return {0, inf, true, true}; }
range nonNegative() { return {0, inf, false, true}; }
range closed(scalar a, scalar b) { return {a, b, false, false}; }
range open(scalar a, scalar b) { return {a, b, true, true}; }
range halfOpen(scalar a, scalar b) { return {a, b, false, true}; }
range openClosed(scalar a, scalar b) { return {a, b, true, false}; }


void checkKeywords(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in "
                << dict.name() << nl
                << "    allowed keywords: " << flatOutput(allowed) << nl
                << exit(FatalIOError);
        }
    }
}


scalar getScalar(const dictionary& dict, const word& key, const range& r)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing keyword '" << key << "' in " << dict.name()
            << nl << "    allowed range: " << r.str().c_str() << nl
            << exit(FatalIOError);
    }
    const scalar x = dict.get<scalar>(key, keyType::LITERAL);
    if (!r.contains(x))
    {
        FatalIOErrorInFunction(dict)
            << "Value " << key << " = " << x << " in " << dict.name()
            << " is out of range" << nl
            << "    allowed range: " << r.str().c_str() << nl
            << exit(FatalIOError);
    }
    return x;
}


scalar getScalar
(
    const dictionary& dict, const word& key, const range& r, scalar deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getScalar(dict, key, r);
}


label getLabel(const dictionary& dict, const word& key, label min, label max)
{
    const label n = dict.get<label>(key, keyType::LITERAL);
    if (n < min || n > max)
    {
        FatalIOErrorInFunction(dict)
            << "Value " << key << " = " << n << " in " << dict.name()
            << " is out of range" << nl
            << "    allowed range: [" << min << ", " << max << "]" << nl
            << exit(FatalIOError);
    }
    return n;
}


word getChoice(const dictionary& dict, const word& key, const wordList& choices)
{
    const word w = dict.get<word>(key, keyType::LITERAL);
    if (!choices.found(w))
    {
        unknownWord(dict, key, w, choices);
    }
    return w;
}


word spelling(const dictionary& dict, const word& key, const word& alias)
{
    const bool k = dict.found(key, keyType::LITERAL);
    const bool a = dict.found(alias, keyType::LITERAL);
    if (k && a)
    {
        FatalIOErrorInFunction(dict)
            << dict.name() << " gives both " << key << " and " << alias
            << ", two spellings of one entry" << nl
            << "    keep one of them" << nl << exit(FatalIOError);
    }
    return a ? alias : key;
}


void unknownWord
(
    const dictionary& dict, const word& key, const word& w,
    const wordList& allowed
)
{
    FatalIOErrorInFunction(dict)
        << "Unknown " << key << " '" << w << "' in " << dict.name()
        << nl << "    allowed: " << flatOutput(allowed) << nl
        << exit(FatalIOError);
}


word getChoice
(
    const dictionary& dict, const word& key, const wordList& choices,
    const word& deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getChoice(dict, key, choices);
}


const dictionary& subDict(const dictionary& dict, const word& key)
{
    if (!dict.isDict(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << key << "' in "
            << dict.name() << nl
            << exit(FatalIOError);
    }
    return dict.subDict(key);
}

} // End namespace checkedDictionary
} // End namespace Foam
