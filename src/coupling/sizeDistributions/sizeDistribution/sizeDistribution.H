/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistribution

Description
    The diameters [m] of the particles a patch injector delivers: the
    sizeDistribution dictionary of the injector, in DPMFoam's syntax (the
    distributionModels of OpenFOAM v1912: same names, same keywords, same
    samplers)

    \verbatim
    sizeDistribution
    {
        type        RosinRammler;
        RosinRammlerDistribution
        {
            minValue    150e-6;
            maxValue    300e-6;
            d           75e-6;
            n           3.5;
        }
    }
    \endverbatim

    or in the project's flat syntax (kept for the cases written for it: the
    same samples as before):

    \verbatim
    sizeDistribution
    {
        type        RosinRammler;   // fixed (d) | normal (d, standardDeviation,
        d           225e-6;         //   minDiameter, maxDiameter) | RosinRammler
        n           3.5;            //   (d, n, minDiameter, maxDiameter)
        minDiameter 150e-6;
        maxDiameter 300e-6;
    }
    \endverbatim

    The flat syntax is the one used when there is no <type>Distribution
    sub-dictionary: fixed is fixedValue, normal is truncatedNormal and
    RosinRammler is truncatedRosinRammler (truncated, not shifted as DPMFoam's
    RosinRammler). The draws use the injector's random generator, whose state
    the restart files keep. The formulas live in src/particleSizes (plain
    C++, unit-tested).

SourceFiles
    sizeDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef sizeDistribution_H
#define sizeDistribution_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

#include <random>

namespace Foam
{

class sizeDistribution
{
public:

    //- Runtime type information
    TypeName("sizeDistribution");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sizeDistribution,
        dictionary,
        (const dictionary& coeffs),
        (coeffs)
    );

    //- coeffs: the <type>Distribution dictionary
    explicit sizeDistribution(const dictionary& coeffs);

    virtual ~sizeDistribution() = default;

    //- From an injector's sizeDistribution dictionary, either syntax. A
    //  misspelt type: FatalIOError naming the file, the keyword 'type' and the
    //  available distributions.
    static autoPtr<sizeDistribution> New(const dictionary& dict);

    //- One diameter [m]
    virtual scalar sample(std::mt19937_64& rng) const = 0;

    //- Smallest and largest diameter that can be drawn [m]
    virtual scalar minDiameter() const = 0;
    virtual scalar maxDiameter() const = 0;

    //- The mean of the distribution [m] (by number)
    virtual scalar meanDiameter() const = 0;
};


//- The distribution of a plain C++ law of src/particleSizes
template<class Law>
class sizeDistributionLaw
:
    public sizeDistribution
{
protected:

    const Law law_;

public:

    sizeDistributionLaw(const dictionary& coeffs, const Law& law)
    :
        sizeDistribution(coeffs),
        law_(law)
    {}

    virtual scalar sample(std::mt19937_64& rng) const
    {
        return law_.sample(rng);
    }

    virtual scalar minDiameter() const { return law_.min(); }
    virtual scalar maxDiameter() const { return law_.max(); }
    virtual scalar meanDiameter() const { return law_.mean(); }
};


namespace sizeDistributions
{

//- The window keywords minValue and maxValue, 0 < minValue <= maxValue
void readWindow(const dictionary& coeffs, scalar& minValue, scalar& maxValue);

//- Run make() (a constructor of a plain C++ law); a std::invalid_argument it
//  throws becomes a FatalIOError naming coeffs
template<class Make>
auto construct(const dictionary& coeffs, const Make& make) -> decltype(make());

} // End namespace sizeDistributions

} // End namespace Foam

#include "sizeDistributionI.H"

#endif
