/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::erosionModel

Description
    A wall erosion model, chosen by name in the models list of the erosion
    dictionary of constant/demProperties; its coefficients, if it has any,
    come from the sub-dictionary of its name next to the list:

    \verbatim
    erosion
    {
        models          (SIEM Finnie);
        rateWindowStart 0.03;
        Finnie          {}            // optional: Finnie's coefficients
    }
    \endverbatim

    The built-in models (SIEM, Finnie: doc/physics.md, sections 2 and 3)
    switch on their part of src/erosion's accumulator, which evaluates every
    model that is on in one pass over the wall contacts of a DEM step; a
    model that is off costs nothing.

SourceFiles
    erosionModel.C

\*---------------------------------------------------------------------------*/

#ifndef erosionModel_H
#define erosionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

#include "erosion/ErosionAccumulator.hpp"

namespace Foam
{

class erosionModel
{
protected:

    //- Stop when a model without coefficients is given some
    static void checkNoCoefficients(const dictionary& coeffs, const word& name);

public:

    TypeName("erosionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        erosionModel,
        dictionary,
        (const dictionary& coeffs),
        (coeffs)
    );

    explicit erosionModel(const dictionary&) {}

    virtual ~erosionModel() = default;

    //- The model named `name`; its coefficients from the optional
    //  sub-dictionary of that name in erosionDict. A misspelt name stops the
    //  run naming the file, the word and the available models.
    static autoPtr<erosionModel> New
    (
        const word& name,
        const dictionary& erosionDict
    );

    //- Switch the model on in the accumulator's set of models
    virtual void enable(::erosion::Models& models) const = 0;
};

} // End namespace Foam

#endif
