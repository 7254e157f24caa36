/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "turbulentDispersion.H"
#include "turbulenceModel.H"
#include "fluidForces/TurbulentDispersion.hpp"

#include <istream>
#include <ostream>
#include <sstream>
#include <string>

using namespace Foam;

namespace
{

//- Digits of a double written and read back
constexpr int exactDigits = 17;

//- The tag of the eddies in the restart state
const std::string stateTag = "dispersion";

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

turbulentDispersion::turbulentDispersion
(
    const fvMesh& mesh,
    dem::Engine& engine,
    const demSettings::coupling& settings
)
:
    mesh_(mesh),
    on_(settings.dispersion != demSettings::dispersionModel::none),
    seed_(std::uint64_t(settings.dispersionSeed)),
    eddies_(nullptr),
    stepIndex_(0)
{
    if (!on_)
    {
        return;
    }
    checkTurbulence();
    const fluid::dispersion::Eddy none;
    eddies_ = &engine.addParticleArray<eddy>
    (
        "demErosion:dispersion:eddy",
        {{none.u[0], none.u[1], none.u[2], none.age}}
    );
}


// * * * * * * * * * * * * * * Private Functions  * * * * * * * * * * * * * //

void turbulentDispersion::checkTurbulence() const
{
    const turbulenceModel* turb =
        mesh_.findObject<turbulenceModel>(turbulenceModel::propertiesName);
    if (!turb)
    {
        FatalErrorInFunction
            << "coupling/dispersion/model stochasticRAS in constant/demProperties"
            << " needs the carrier's turbulence model ("
            << turbulenceModel::propertiesName << "), which this run has not"
            << exit(FatalError);
    }
    const word type = turb->getOrDefault<word>("simulationType", "laminar");
    if (type != "RAS")
    {
        FatalIOErrorInFunction(*turb)
            << "coupling/dispersion/model stochasticRAS in constant/demProperties"
            << " takes k and epsilon of a RAS model, but " << turb->objectPath()
            << " sets simulationType " << type << nl
            << "    "
            << (
                   type == "laminar"
                 ? "a laminar carrier has no turbulence to disperse the particles"
                 : "an LES resolves the fluctuations that it carries"
               )
            << ": set simulationType RAS with a RAS model (kEpsilon,"
            << " realizableKE, kOmegaSST, ...), or coupling/dispersion/model none"
            << exit(FatalIOError);
    }
    Info<< "demCloud: turbulent dispersion stochasticRAS (eddy interaction"
        << " model; k and epsilon of the RAS model "
        << turb->subDict("RAS").getOrDefault<word>("RASModel", "?")
        << "), seed " << label(seed_) << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void turbulentDispersion::beginStep()
{
    const turbulenceModel& turb =
        mesh_.lookupObject<turbulenceModel>(turbulenceModel::propertiesName);
    k_ = turb.k();
    epsilon_ = turb.epsilon();
    stepIndex_ = std::uint64_t(mesh_.time().timeIndex());
}


void turbulentDispersion::endStep()
{
    k_.clear();
    epsilon_.clear();
}


vector turbulentDispersion::fluctuation
(
    const std::size_t i,
    const std::int64_t id,
    const label c,
    const vector& U,
    const vector& v,
    const label subStep
)
{
    namespace fd = fluid::dispersion;
    eddy& s = (*eddies_)[i];
    const scalar k = k_()[c];
    const vector u(s[0], s[1], s[2]);
    const scalar T = fd::eddyLifetime(k, epsilon_()[c], mag(U + u - v));
    fd::Eddy e;
    e.u = {{s[0], s[1], s[2]}};
    e.age = s[3];
    if
    (
        fd::renew
        (
            e, T, k, fd::drawKey(seed_, id, stepIndex_, std::uint64_t(subStep))
        )
    )
    {
        s = {{e.u[0], e.u[1], e.u[2], 0}};
    }
    return vector(s[0], s[1], s[2]);
}


scalar turbulentDispersion::timeLimit
(
    const std::size_t i,
    const label c,
    const vector& U,
    const vector& v,
    const scalar h
) const
{
    const eddy& s = (*eddies_)[i];
    const scalar T = fluid::dispersion::eddyLifetime
    (
        k_()[c], epsilon_()[c], mag(U + vector(s[0], s[1], s[2]) - v)
    );
    const scalar left = T - s[3] - h;
    return left > 0 ? left : T;
}


scalar turbulentDispersion::speedBound
(
    const volVectorField& U,
    const std::size_t nOwned
) const
{
    namespace fd = fluid::dispersion;
    const scalarField& k = k_();
    scalar gas = 0, UMax = 0;
    forAll(k, c)
    {
        const scalar Uc = mag(U[c]);
        gas = max(gas, Uc + fd::maxNormal*fd::sigma(k[c]));
        UMax = max(UMax, Uc);
    }
    scalar u = 0;
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        const eddy& s = (*eddies_)[i];
        if (s[3] < fd::noEddy)
        {
            u = max(u, mag(vector(s[0], s[1], s[2])));
        }
    }
    return max(gas, UMax + u);
}


void turbulentDispersion::writeState
(
    std::ostream& os,
    const std::size_t nOwned
) const
{
    os << stateTag << " " << nOwned;
    const auto p = os.precision(exactDigits);
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        const eddy& s = (*eddies_)[i];
        os << " " << s[0] << " " << s[1] << " " << s[2] << " " << s[3];
    }
    os << "\n";
    os.precision(p);
}


bool turbulentDispersion::readState(std::istream& is, const std::size_t nOwned)
{
    std::string tag;
    std::size_t n = 0;
    if (!(is >> tag) || tag != stateTag || !(is >> n) || n != nOwned)
    {
        return false;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        eddy& s = (*eddies_)[i];
        is >> s[0] >> s[1] >> s[2] >> s[3];
    }
    return bool(is);
}


// ************************************************************************* //
