// Particle-wall friction coefficients for Finnie's K = 1/mu: one value per
// (particle material, wall patch) pair, with per-patch and global defaults.
// Flat table, lookup is one multiply-add.
#pragma once

#include <vector>

namespace erosion {

class FrictionTable
{
public:
    //- All pairs start at defaultMu. Throws erosion::Error for
    //  nParticleMaterials < 1, nPatches < 0, or defaultMu outside [0, inf).
    FrictionTable(int nParticleMaterials, int nPatches, double defaultMu);

    //- mu of a wall patch for every particle material.
    void setPatch(int patch, double mu);

    //- mu of one particle material on one patch.
    void set(int particleMaterial, int patch, double mu);

    //- Lookup; throws erosion::Error for indices out of range.
    double mu(int particleMaterial, int patch) const;

    int nParticleMaterials() const { return nMat_; }
    int nPatches() const { return nPatch_; }

private:
    void checkPatch(int patch) const;
    void checkMaterial(int particleMaterial) const;

    int nMat_;
    int nPatch_;
    std::vector<double> mu_;   // [particleMaterial*nPatch_ + patch]
};

} // namespace erosion
