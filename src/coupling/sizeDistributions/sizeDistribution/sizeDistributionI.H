/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "error.H"

#include <stdexcept>

template<class Make>
auto Foam::sizeDistributions::construct
(
    const dictionary& coeffs,
    const Make& make
) -> decltype(make())
{
    try
    {
        return make();
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(coeffs)
            << e.what() << " (" << coeffs.name() << ")" << nl
            << exit(FatalIOError);
    }
    return make();   // not reached
}
