/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

    The heap kept by the solver's process (glibc's malloc): every block from
    the heap, none given back to the system while the run lasts.

    A CFD step allocates and frees its temporary fields (a volTensorField of
    grad(U) is 1.4 MB on 19264 cells) several times over. glibc hands a block
    above its mmap threshold to the system at once and trims the heap's free
    top above its trim threshold, both thresholds moving with the history of
    the process's allocations: so whether each temporary field comes back as
    fresh pages (a page fault and zeroing per 4 kB) depends on what else the
    run allocated, the particles' arrays included. On the elbow tutorial's
    gas-only steps the same steps took 3.9 or 4.7 s with two settings of
    coupling/interpolationUpdate that change nothing in the gas
    (doc/architecture.md, "The heap"). The run's memory is its peak, as with
    a preallocated solver.

    A user's own setting of glibc's malloc (GLIBC_TUNABLES with
    glibc.malloc.*, MALLOC_MMAP_MAX_, MALLOC_MMAP_THRESHOLD_,
    MALLOC_TRIM_THRESHOLD_ in the environment) is left as it is.
\*---------------------------------------------------------------------------*/

#ifndef demErosionFoam_heapSettings_H
#define demErosionFoam_heapSettings_H

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace heapSettings
{

//- Keep the heap (see above); false where the environment sets it or the
//  C library is not glibc
inline bool keep()
{
#if defined(__GLIBC__)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if
    (
        (tunables && std::strstr(tunables, "glibc.malloc."))
     || std::getenv("MALLOC_MMAP_MAX_")
     || std::getenv("MALLOC_MMAP_THRESHOLD_")
     || std::getenv("MALLOC_TRIM_THRESHOLD_")
    )
    {
        return false;
    }
    // No block of its own pages, no trimming (-1: never, mallopt(3))
    return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, -1) == 1;
#else
    return false;
#endif
}

} // namespace heapSettings

#endif
