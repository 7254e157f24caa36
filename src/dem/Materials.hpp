// Materials (E, nu, rho) and material-pair contact properties (e, mu, mu_r, law).
// Particles and walls both refer to materials by index.
#pragma once

#include "dem/ContactLaws.hpp"

#include <string>
#include <vector>

namespace dem {

struct Material
{
    std::string name;
    double youngsModulus = 0;  //!< E [Pa], > 0
    double poissonRatio = 0;   //!< nu, in [0, 0.5)
    double density = 0;        //!< rho [kg/m^3], > 0
};

//- Contact properties of one pair of materials (physics 1.1-1.4).
struct PairProperties
{
    double restitution = 0.5;        //!< e in (0, 1]
    double friction = 0.5;           //!< mu >= 0
    double rollingFriction = 0;      //!< mu_r >= 0 (used with RollingLaw::ConstantTorque)
    NormalLaw normal = NormalLaw::HertzMindlin;
    RollingLaw rolling = RollingLaw::None;
    double linearStiffness = 0;      //!< k_n [N/m] (> 0, linear law only)
    double linearStiffnessRatio = 2.0/7.0;  //!< k_t/k_n (linear law only)
};

//- Validated table of materials and of the coefficients of every defined pair.
class MaterialTable
{
public:
    //- Add a material; throws dem::Error on E <= 0, nu outside [0, 0.5),
    //  rho <= 0. Returns its index.
    int add(const Material& m);

    //- Define the contact properties of pair (a, b) (symmetric). Throws on
    //  e outside (0, 1], mu < 0, mu_r < 0, bad linear stiffness, bad index.
    void setPair(int a, int b, const PairProperties& p);

    int size() const { return static_cast<int>(materials_.size()); }
    const Material& operator[](int i) const { return materials_[i]; }
    bool hasPair(int a, int b) const { return defined_[index(a, b)] != 0; }
    const PairProperties& pair(int a, int b) const { return props_[index(a, b)]; }

    //- Derived coefficients of pair (a, b); valid only if hasPair(a, b).
    const contact::PairCoefficients& coefficients(int a, int b) const
    {
        return coeffs_[index(a, b)];
    }

    //- Flat n x n table for the contact loops.
    const contact::PairCoefficients* table() const { return coeffs_.data(); }

    //- Throws dem::Error naming the material if i is not a valid index.
    void checkIndex(int i, const char* what) const;

private:
    std::size_t index(int a, int b) const
    {
        return static_cast<std::size_t>(a)*materials_.size() + static_cast<std::size_t>(b);
    }
    void resize(int nOld);

    std::vector<Material> materials_;
    std::vector<PairProperties> props_;
    std::vector<contact::PairCoefficients> coeffs_;
    std::vector<char> defined_;
};

} // namespace dem
