// Per-particle arrays that the engine keeps aligned with its particles (the
// grow_arrays/copy_arrays idea of LAMMPS): a caller registers an array with
// Engine::addParticleArray and finds entry i at particle index i after every
// insertion, removal, sort, ghost exchange and restart, without keeping it in
// step by hand.
//
// The reorder operations are written once, as templates on std::vector
// (namespace particleArrays); the engine applies them to its own arrays
// directly and to the registered arrays through one virtual call per array
// per reorder (never per particle per step).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dem {

namespace particleArrays {

//- A new slot is appended at the end; move it to index i, the entries
//  [i, end - 1) one place up (their order kept).
template<class T, class A>
void rotateLastTo(std::vector<T, A>& a, std::size_t i)
{
    std::rotate(a.begin() + static_cast<std::ptrdiff_t>(i), a.end() - 1, a.end());
}

//- Keep the entries with oldToNew[i] >= 0, in order (oldToNew is monotonic
//  over the kept entries: 0, 1, 2, ...).
template<class T, class A>
void compact(std::vector<T, A>& a, const std::vector<std::int32_t>& oldToNew)
{
    std::size_t m = 0;
    for (std::size_t i = 0; i < oldToNew.size(); ++i)
    {
        if (oldToNew[i] >= 0) a[m++] = a[i];
    }
    a.resize(m);
}

//- new[k] = old[perm[k]] (capacity becomes the size).
template<class T, class A>
void permute(std::vector<T, A>& a, const std::vector<std::int32_t>& perm)
{
    std::vector<T, A> tmp(a.size());
    for (std::size_t k = 0; k < perm.size(); ++k) tmp[k] = a[perm[k]];
    a.swap(tmp);
}

template<class T, class A>
std::size_t bytes(const std::vector<T, A>& a)
{
    return a.capacity()*sizeof(T);
}

//- The operations of ParticleArrayBase on an engine-owned std::vector with
//  its initial value, without a virtual call (the engine's own arrays).
template<class V>
struct VectorRef
{
    V& a;
    typename std::remove_const<V>::type::value_type initial;

    void resize(std::size_t n) { a.resize(n, initial); }
    void reserve(std::size_t n) { a.reserve(n); }
    void shrinkToFit() { a.shrink_to_fit(); }
    void rotateLastTo(std::size_t i) { particleArrays::rotateLastTo(a, i); }
    void compact(const std::vector<std::int32_t>& oldToNew) { particleArrays::compact(a, oldToNew); }
    void permute(const std::vector<std::int32_t>& perm) { particleArrays::permute(a, perm); }
    void resetEntry(std::size_t i) { a[i] = initial; }
    std::size_t bytes() const { return particleArrays::bytes(a); }
};

template<class V, class T>
VectorRef<V> ref(V& a, const T& initial)
{
    return VectorRef<V>{a, initial};
}

} // namespace particleArrays

//- The engine's handle on a registered array, whatever its type.
class ParticleArrayBase
{
public:
    virtual ~ParticleArrayBase() = default;
    ParticleArrayBase(const ParticleArrayBase&) = delete;
    ParticleArrayBase& operator=(const ParticleArrayBase&) = delete;

    const std::string& name() const { return name_; }

    // used by the engine only:
    virtual void resize(std::size_t n) = 0;       //!< new entries get the initial value
    virtual void reserve(std::size_t n) = 0;
    virtual void shrinkToFit() = 0;
    virtual void rotateLastTo(std::size_t i) = 0; //!< as Engine::appendOwned does
    virtual void compact(const std::vector<std::int32_t>& oldToNew) = 0;  //!< -1: removed
    virtual void permute(const std::vector<std::int32_t>& perm) = 0;      //!< new[k] = old[perm[k]]
    virtual void resetEntry(std::size_t i) = 0;   //!< entry i back to the initial value
    virtual std::size_t bytes() const = 0;        //!< capacity*sizeof(T)

protected:
    explicit ParticleArrayBase(std::string name) : name_(std::move(name)) {}

private:
    std::string name_;
};

//- One value of type T per particle (owned and ghosts), indexed like
//  Engine::positions(). T must be copyable and default-constructible.
template<class T>
class ParticleArray final : public ParticleArrayBase
{
    static_assert(!std::is_same<T, bool>::value,
        "ParticleArray<bool> would be a packed std::vector<bool>: use char or std::uint8_t");

public:
    ParticleArray(std::string name, const T& initial, std::size_t n)
    :
        ParticleArrayBase(std::move(name)), initial_(initial), values_(n, initial)
    {}

    T& operator[](std::size_t i) { return values_[i]; }
    const T& operator[](std::size_t i) const { return values_[i]; }
    std::size_t size() const { return values_.size(); }
    T* data() { return values_.data(); }
    const T* data() const { return values_.data(); }
    //- The entries themselves; do not resize them (the engine does).
    std::vector<T>& values() { return values_; }
    const std::vector<T>& values() const { return values_; }
    //- The value of every new slot.
    const T& initial() const { return initial_; }
    //- Set every entry to v.
    void fill(const T& v) { std::fill(values_.begin(), values_.end(), v); }

    void resize(std::size_t n) override { values_.resize(n, initial_); }
    void reserve(std::size_t n) override { values_.reserve(n); }
    void shrinkToFit() override { values_.shrink_to_fit(); }
    void rotateLastTo(std::size_t i) override { particleArrays::rotateLastTo(values_, i); }
    void compact(const std::vector<std::int32_t>& oldToNew) override
    {
        particleArrays::compact(values_, oldToNew);
    }
    void permute(const std::vector<std::int32_t>& perm) override
    {
        particleArrays::permute(values_, perm);
    }
    void resetEntry(std::size_t i) override { values_[i] = initial_; }
    std::size_t bytes() const override { return particleArrays::bytes(values_); }

private:
    T initial_;
    std::vector<T> values_;
};

} // namespace dem
