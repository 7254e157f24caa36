/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::contactModels::linear

Description
    Linear spring-dashpot (physics 1.3). Keywords of the pair's entry:
        stiffness       k_n [N/m], > 0, mandatory
        stiffnessRatio  k_t/k_n, > 0, default 2/7

\*---------------------------------------------------------------------------*/

#ifndef contactModels_linear_H
#define contactModels_linear_H

#include "contactModel.H"

namespace Foam
{
namespace contactModels
{

class linear
:
    public contactModel
{
public:

    TypeName("linear");

    explicit linear(const dictionary& pairDict);

    virtual wordList keywords() const;

    virtual void set(dem::PairProperties& p) const;
};

} // End namespace contactModels
} // End namespace Foam

#endif
