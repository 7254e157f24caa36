/*---------------------------------------------------------------------------*\
    A drag law of a user library (case test userDragLaw).

Class
    Foam::dragModels::scaledStokes

Description
    Stokes drag scaled by a factor: K = factor 3 pi mu d, the factor from

    \verbatim
    coupling
    {
        drag                scaledStokes;
        scaledStokesCoeffs  { factor 2; }
    }
    \endverbatim

    Built with wmake against the project's coupling library and loaded with
    libs ("libuserDragLaw.so"); in system/controlDict.

\*---------------------------------------------------------------------------*/

#ifndef scaledStokes_H
#define scaledStokes_H

#include "dragModel.H"

namespace Foam
{
namespace dragModels
{

class scaledStokes
:
    public dragModel
{
    const scalar factor_;

public:

    TypeName("scaledStokes");

    explicit scaledStokes(const dictionary& coeffs);

    virtual scalar K(const fluid::DragInput& in, scalar dMean) const;
};

} // End namespace dragModels
} // End namespace Foam

#endif
