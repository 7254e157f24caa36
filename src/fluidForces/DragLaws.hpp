// Drag laws of unresolved CFD-DEM (physics 4.2), plain C++17.
//
// Every law is written as a drag coefficient K [kg/s] such that the drag on one
// particle is F_d = K (U - v), U the fluid velocity at the particle, v the particle
// velocity. K stays finite at zero slip (Stokes limit), so the coupling can use it
// implicitly. Reynolds numbers: Re_s = rho_f |U - v| d / mu_f (single particle),
// Re = alpha_f Re_s (superficial, used by Di Felice and Beetstra).
#pragma once

#include <string>

namespace fluid {

enum class DragModel
{
    SchillerNaumann,   //!< dilute, single sphere
    DiFelice,          //!< Di Felice (1994): voidage function alpha^(2-chi)
    Gidaspow,          //!< Ergun (alpha_f <= 0.8) / Wen-Yu (alpha_f > 0.8)
    Beetstra           //!< Beetstra, van der Hoef, Kuipers (2007), lattice-Boltzmann fit
};

//- The model of a name (SchillerNaumann, DiFelice, Gidaspow, Beetstra);
//  throws std::invalid_argument listing the valid names.
DragModel dragModelFromName(const std::string& name);
const char* dragModelName(DragModel m);

struct DragInput
{
    double d;        //!< particle diameter [m]
    double alphaF;   //!< fluid volume fraction at the particle, (0, 1]
    double rhoF;     //!< fluid density [kg/m3]
    double muF;      //!< fluid dynamic viscosity [Pa s]
    double slip;     //!< |U - v| [m/s]
};

//- Schiller-Naumann: C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, else 0.44
double schillerNaumannCd(double Re);

//- Di Felice: C_D = (0.63 + 4.8/sqrt(Re))^2 and
//  chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)
double diFeliceCd(double Re);
double diFeliceChi(double Re);

//- Beetstra et al. (2007), monodisperse normalised drag
//  F = F_d / (3 pi mu d alpha_f |U - v|), phi = 1 - alpha_f solid fraction,
//  Re superficial. F -> 1 (Stokes) as phi -> 0 and Re -> 0.
//  In a polydisperse bed each particle uses its own diameter in d and Re and the
//  local solid fraction (the bidisperse size correction of the paper is not applied).
double beetstraF(double phi, double Re);

//- Drag coefficient K [kg/s] of one particle: F_d = K (U - v)
double dragCoefficient(DragModel m, const DragInput& in);

//- Terminal settling velocity [m/s] of one sphere in a quiescent fluid under
//  gravity g [m/s2] (with buoyancy): (rho_p - rho_f) V g = K(v_t) v_t, solved by
//  bisection to relative 1e-12.
double terminalVelocity
(
    DragModel m, double d, double rhoP, double rhoF, double muF, double g,
    double alphaF = 1.0
);

} // namespace fluid
