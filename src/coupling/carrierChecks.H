/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Namespace
    Foam::carrierChecks

Description
    A carrier field that is not finite stops the run before anything is
    written, with a message that names the field, the cell or the boundary
    face, the value and what to change:
      - read(): a field file whose value is not a number ('nan', 'inf',
        '1e400' in ASCII) names the file, its line and the entry (cell) of
        the list, in place of OpenFOAM's bare token error;
      - finite(): the cells and the boundary faces of a field (a binary file
        holding a NaN, a boundary condition that gives one, a diverging
        solution); one pass over the cells, once or twice a CFD step;
      - finiteBoundary(): the boundary faces only (after a matrix assembly
        has evaluated the boundary conditions, before the solve);
      - watch(): a floating-point exception (OpenFOAM's FOAM_SIGFPE trap: a
        NaN or an infinity produced, an overflow) names the stage of the CFD
        step that raised it and the largest or non-finite value of U and p,
        before OpenFOAM's own stack trace.

\*---------------------------------------------------------------------------*/

#ifndef carrierChecks_H
#define carrierChecks_H

#include "volFields.H"

namespace Foam
{
namespace carrierChecks
{

//- When a check is made: what a user should change differs
enum class stage
{
    read,      //!< the field as read from its file
    solved     //!< after an equation of the CFD step
};

//- Read a volScalarField or volVectorField (IOobject MUST_READ); a value
//  that is not a number stops the run naming the file, line and cell
template<class FieldType>
autoPtr<FieldType> read(const IOobject& io, const fvMesh& mesh);

//- Stop when a value of the cells or the boundary faces is not finite;
//  what: the step of the run ("after the momentum equation", ...)
void finite(const volScalarField& f, stage s, const string& what);
void finite(const volVectorField& f, stage s, const string& what);

//- Stop when a boundary value is not finite (after a matrix assembly has
//  evaluated the boundary conditions)
void finiteBoundary(const volScalarField& f, const string& what);
void finiteBoundary(const volVectorField& f, const string& what);

//- Report floating-point exceptions with the stage of the CFD step and the
//  state of U and p (installs a SIGFPE handler that runs before OpenFOAM's)
void watch(const volVectorField* U, const volScalarField* p);

//- The stage of the CFD step that the floating-point report names
void setStage(const char* what);

} // End namespace carrierChecks
} // End namespace Foam

#endif

// ************************************************************************* //
