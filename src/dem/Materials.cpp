#include "dem/Materials.hpp"

#include "dem/Error.hpp"

#include <cmath>

namespace dem {

int MaterialTable::add(const Material& m)
{
    const std::string who = "material '" + m.name + "': ";
    if (!(m.youngsModulus > 0) || !std::isfinite(m.youngsModulus))
        detail::fail(who, "Young's modulus E = ", m.youngsModulus, " Pa is not allowed (must be > 0)");
    if (!(m.poissonRatio >= 0 && m.poissonRatio < 0.5))
        detail::fail(who, "Poisson ratio nu = ", m.poissonRatio, " is outside the allowed range [0, 0.5)");
    if (!(m.density > 0) || !std::isfinite(m.density))
        detail::fail(who, "density rho = ", m.density, " kg/m^3 is not allowed (must be > 0)");

    const int nOld = size();
    materials_.push_back(m);
    resize(nOld);
    return nOld;
}

void MaterialTable::resize(int nOld)
{
    const int n = size();
    std::vector<PairProperties> props(static_cast<std::size_t>(n*n));
    std::vector<contact::PairCoefficients> coeffs(props.size());
    std::vector<char> defined(props.size(), 0);
    for (int a = 0; a < nOld; ++a)
    {
        for (int b = 0; b < nOld; ++b)
        {
            const std::size_t o = static_cast<std::size_t>(a*nOld + b);
            const std::size_t k = static_cast<std::size_t>(a*n + b);
            props[k] = props_[o];
            coeffs[k] = coeffs_[o];
            defined[k] = defined_[o];
        }
    }
    props_.swap(props);
    coeffs_.swap(coeffs);
    defined_.swap(defined);
}

void MaterialTable::checkIndex(int i, const char* what) const
{
    if (i < 0 || i >= size())
        detail::fail(what, ": material index ", i, " is outside the allowed range [0, ", size(), ")");
}

void MaterialTable::setPair(int a, int b, const PairProperties& p)
{
    checkIndex(a, "setPair");
    checkIndex(b, "setPair");
    const std::string who =
        "pair (" + materials_[a].name + ", " + materials_[b].name + "): ";
    if (!(p.restitution > 0 && p.restitution <= 1))
        detail::fail(who, "restitution e = ", p.restitution, " is outside the allowed range (0, 1]");
    if (!(p.friction >= 0) || !std::isfinite(p.friction))
        detail::fail(who, "friction mu = ", p.friction, " is not allowed (must be >= 0)");
    if (!(p.rollingFriction >= 0) || !std::isfinite(p.rollingFriction))
        detail::fail(who, "rolling friction mu_r = ", p.rollingFriction, " is not allowed (must be >= 0)");
    if (p.normal == NormalLaw::LinearSpringDashpot)
    {
        if (!(p.linearStiffness > 0) || !std::isfinite(p.linearStiffness))
            detail::fail(who, "linear stiffness k_n = ", p.linearStiffness, " N/m is not allowed (must be > 0)");
        if (!(p.linearStiffnessRatio > 0) || !std::isfinite(p.linearStiffnessRatio))
            detail::fail(who, "stiffness ratio k_t/k_n = ", p.linearStiffnessRatio, " is not allowed (must be > 0)");
    }

    const Material& A = materials_[a];
    const Material& B = materials_[b];
    const contact::PairCoefficients c = contact::makePairCoefficients
    (
        A.youngsModulus, A.poissonRatio, B.youngsModulus, B.poissonRatio,
        p.restitution, p.friction, p.rollingFriction, p.normal, p.rolling,
        p.linearStiffness, p.linearStiffnessRatio
    );
    for (const std::size_t k : {index(a, b), index(b, a)})
    {
        props_[k] = p;
        coeffs_[k] = c;
        defined_[k] = 1;
    }
}

} // namespace dem
