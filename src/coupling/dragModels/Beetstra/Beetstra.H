/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::dragModels::Beetstra

Description
    Beetstra, van der Hoef and Kuipers (2007), with the polydisperse size
    correction built on the Sauter mean diameter of the particle's cell
    (physics 4.2, fluid::beetstraPolydisperseCoefficient): exactly the
    monodisperse law where all particles of a cell are of one size. No
    coefficients: BeetstraCoeffs, if present, must be empty.

\*---------------------------------------------------------------------------*/

#ifndef dragModels_Beetstra_H
#define dragModels_Beetstra_H

#include "dragModel.H"

namespace Foam
{
namespace dragModels
{

class Beetstra
:
    public dragModel
{
public:

    TypeName("Beetstra");

    explicit Beetstra(const dictionary& coeffs);

    virtual scalar K(const fluid::DragInput& in, scalar dMean) const;

    virtual bool needsMeanDiameter() const { return true; }
};

} // End namespace dragModels
} // End namespace Foam

#endif
