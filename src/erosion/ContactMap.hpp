// Open-addressing hash map contactId -> slot (linear probing, backward-shift
// deletion, no allocation once grown). Used for the live contacts of the erosion
// accumulator only.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace erosion {

class ContactMap
{
public:
    static constexpr std::uint64_t emptyKey = std::numeric_limits<std::uint64_t>::max();
    static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();

    ContactMap() { rehash(16); }

    std::size_t size() const { return size_; }

    //- Slot of key, or npos.
    std::uint32_t find(std::uint64_t key) const
    {
        std::size_t i = bucket(key);
        while (true)
        {
            const Entry& e = table_[i];
            if (e.key == key) return e.value;
            if (e.key == emptyKey) return npos;
            i = (i + 1) & mask_;
        }
    }

    //- Insert a key that is not present (key != emptyKey).
    void insert(std::uint64_t key, std::uint32_t value)
    {
        if (2*(size_ + 1) > table_.size())
        {
            rehash(2*table_.size());
        }
        place(key, value);
        ++size_;
    }

    //- Remove key if present; returns true if removed.
    bool erase(std::uint64_t key)
    {
        std::size_t i = bucket(key);
        while (table_[i].key != key)
        {
            if (table_[i].key == emptyKey) return false;
            i = (i + 1) & mask_;
        }
        // backward-shift deletion keeps every probe chain unbroken
        std::size_t hole = i;
        std::size_t j = i;
        while (true)
        {
            j = (j + 1) & mask_;
            if (table_[j].key == emptyKey) break;
            const std::size_t home = bucket(table_[j].key);
            // move j into the hole if its home is not in (hole, j] cyclically
            const bool inRange =
                (hole <= j) ? (hole < home && home <= j) : (hole < home || home <= j);
            if (!inRange)
            {
                table_[hole] = table_[j];
                hole = j;
            }
        }
        table_[hole].key = emptyKey;
        --size_;
        return true;
    }

    void clear()
    {
        for (Entry& e : table_) e.key = emptyKey;
        size_ = 0;
    }

private:
    struct Entry
    {
        std::uint64_t key;
        std::uint32_t value;
    };

    static std::uint64_t mix(std::uint64_t x)
    {
        // splitmix64 finaliser
        x ^= x >> 30; x *= 0xbf58476d1ce4e5b9ULL;
        x ^= x >> 27; x *= 0x94d049bb133111ebULL;
        x ^= x >> 31;
        return x;
    }

    std::size_t bucket(std::uint64_t key) const
    {
        return static_cast<std::size_t>(mix(key)) & mask_;
    }

    void place(std::uint64_t key, std::uint32_t value)
    {
        std::size_t i = bucket(key);
        while (table_[i].key != emptyKey)
        {
            i = (i + 1) & mask_;
        }
        table_[i] = Entry{key, value};
    }

    void rehash(std::size_t n)
    {
        std::vector<Entry> old;
        old.swap(table_);
        table_.assign(n, Entry{emptyKey, 0});
        mask_ = n - 1;
        for (const Entry& e : old)
        {
            if (e.key != emptyKey) place(e.key, e.value);
        }
    }

    std::vector<Entry> table_;
    std::size_t mask_ = 0;
    std::size_t size_ = 0;
};

} // namespace erosion
