#include "erosion/FrictionTable.hpp"

#include "erosion/Error.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace erosion {

namespace {

void checkMu(double mu, const std::string& where)
{
    if (!(std::isfinite(mu) && mu >= 0.0))
    {
        std::ostringstream os;
        os << "erosion: particle-wall friction coefficient mu = " << mu << " (" << where
           << ") is not allowed; allowed range: 0 <= mu < inf (Finnie's K = 1/mu)";
        throw Error(os.str());
    }
}

} // namespace

FrictionTable::FrictionTable(int nParticleMaterials, int nPatches, double defaultMu)
:
    nMat_(nParticleMaterials),
    nPatch_(nPatches)
{
    if (nParticleMaterials < 1)
    {
        throw Error
        (
            "erosion: FrictionTable: number of particle materials = "
          + std::to_string(nParticleMaterials) + " is not allowed; allowed range: >= 1"
        );
    }
    if (nPatches < 0)
    {
        throw Error
        (
            "erosion: FrictionTable: number of patches = " + std::to_string(nPatches)
          + " is not allowed; allowed range: >= 0"
        );
    }
    checkMu(defaultMu, "default");
    mu_.assign(static_cast<std::size_t>(nMat_)*static_cast<std::size_t>(nPatch_), defaultMu);
}

void FrictionTable::checkPatch(int patch) const
{
    if (patch < 0 || patch >= nPatch_)
    {
        throw Error
        (
            "erosion: FrictionTable: patch index " + std::to_string(patch)
          + " out of range; allowed range: 0.." + std::to_string(nPatch_ - 1)
        );
    }
}

void FrictionTable::checkMaterial(int particleMaterial) const
{
    if (particleMaterial < 0 || particleMaterial >= nMat_)
    {
        throw Error
        (
            "erosion: FrictionTable: particle material index "
          + std::to_string(particleMaterial) + " out of range; allowed range: 0.."
          + std::to_string(nMat_ - 1)
        );
    }
}

void FrictionTable::setPatch(int patch, double mu)
{
    checkPatch(patch);
    checkMu(mu, "patch " + std::to_string(patch));
    for (int m = 0; m < nMat_; ++m)
    {
        mu_[m*nPatch_ + patch] = mu;
    }
}

void FrictionTable::set(int particleMaterial, int patch, double mu)
{
    checkPatch(patch);
    checkMaterial(particleMaterial);
    checkMu
    (
        mu,
        "particle material " + std::to_string(particleMaterial) + ", patch "
      + std::to_string(patch)
    );
    mu_[particleMaterial*nPatch_ + patch] = mu;
}

double FrictionTable::mu(int particleMaterial, int patch) const
{
    checkPatch(patch);
    checkMaterial(particleMaterial);
    return mu_[particleMaterial*nPatch_ + patch];
}

} // namespace erosion
