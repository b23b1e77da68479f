// ROS's reader resizes a vector to the length its prefix claims before it reads the elements: four bytes can
// ask for gigabytes. The message harnesses replace the global allocation functions (every form, so that new and
// delete always pair up, under AddressSanitizer too) with ones that refuse more than 16 MB (inputs are at most 64 KB) with std::bad_alloc:
// such an input ends as ROS's refusal instead of exhausting the machine. Include in one translation unit only.
#pragma once

#include <cstdlib>
#include <new>

namespace gafro_fuzz
{
    inline constexpr std::size_t allocation_bound = std::size_t(16) << 20;
    /// The bound holds while a harness runs (a BoundedScope is alive), not for libFuzzer's own tables.
    inline bool bounding = false;

    struct BoundedScope
    {
        BoundedScope()
        {
            bounding = true;
        }
        ~BoundedScope()
        {
            bounding = false;
        }
        BoundedScope(const BoundedScope &) = delete;
        BoundedScope &operator=(const BoundedScope &) = delete;
    };

    inline void *allocate(std::size_t size, std::size_t alignment)
    {
        if (bounding && size > allocation_bound)
        {
            return nullptr;
        }
        const std::size_t n = size == 0 ? 1 : size;
        return alignment <= alignof(std::max_align_t) ? std::malloc(n) : std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment);
    }

    inline void *allocateOrThrow(std::size_t size, std::size_t alignment)
    {
        if (void *p = allocate(size, alignment))
        {
            return p;
        }
        throw std::bad_alloc();
    }
}  // namespace gafro_fuzz

void *operator new(std::size_t n) { return gafro_fuzz::allocateOrThrow(n, 0); }
void *operator new[](std::size_t n) { return gafro_fuzz::allocateOrThrow(n, 0); }
void *operator new(std::size_t n, const std::nothrow_t &) noexcept { return gafro_fuzz::allocate(n, 0); }
void *operator new[](std::size_t n, const std::nothrow_t &) noexcept { return gafro_fuzz::allocate(n, 0); }
void *operator new(std::size_t n, std::align_val_t a) { return gafro_fuzz::allocateOrThrow(n, static_cast<std::size_t>(a)); }
void *operator new[](std::size_t n, std::align_val_t a) { return gafro_fuzz::allocateOrThrow(n, static_cast<std::size_t>(a)); }
void *operator new(std::size_t n, std::align_val_t a, const std::nothrow_t &) noexcept { return gafro_fuzz::allocate(n, static_cast<std::size_t>(a)); }
void *operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t &) noexcept { return gafro_fuzz::allocate(n, static_cast<std::size_t>(a)); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
void operator delete(void *p, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete[](void *p, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete(void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::align_val_t, const std::nothrow_t &) noexcept { std::free(p); }
void operator delete[](void *p, std::align_val_t, const std::nothrow_t &) noexcept { std::free(p); }
