// topology/address_ordered_arena.hpp — an allocator whose addresses grow with the order of allocation, so that
// containers ordered by pointer (CGAL's handles) iterate the same way in every run.
//
// Why: CGAL's mean curvature flow copies the mesh into a Polyhedron_3 (one heap node per vertex, halfedge and
// face) and collapses edges in the order of a std::set of its edge handles, i.e. of their addresses
// (Mean_curvature_flow_skeletonization::collapse_short_edges). With the default allocator the skeleton of the
// same part changed with whatever the process had allocated before (a longer file path was enough). Inside an
// AddressOrderedArena scope, CGAL_ALLOCATOR allocations come from one reserved range by a bump pointer, so the
// order of addresses is the order of allocation, which depends on the input alone. Only the translation unit
// that runs the flow defines CGAL_ALLOCATOR to this allocator (topology/skeleton_centerline.cpp).
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace rf::topology {

/// The process-wide reserved range and its bump pointer. Memory is reserved once (untouched pages cost
/// nothing) and reused from the start by each scope; freeing inside a scope does nothing.
class AddressOrderedArena {
 public:
  static constexpr std::size_t kReserve = std::size_t(16) << 30;  // 16 GiB of address space, not of memory

  /// Allocations of the allocator below come from the arena while a Scope lives (scopes do not nest).
  class Scope {
   public:
    Scope() {
      AddressOrderedArena& a = instance();
      if (a.base_ && !a.active_) a.active_ = true, a.next_ = a.base_;
    }
    ~Scope() {
      AddressOrderedArena& a = instance();
      if (!a.active_) return;
      a.active_ = false;
      // Give the touched pages back (the next scope starts from the bottom again).
      if (a.next_ > a.base_) madvise(a.base_, static_cast<std::size_t>(a.next_ - a.base_), MADV_DONTNEED);
      a.next_ = a.base_;
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };

  static AddressOrderedArena& instance() {
    static AddressOrderedArena arena;
    return arena;
  }

  void* allocate(std::size_t bytes) {
    if (!active_) return ::operator new(bytes);
    const std::size_t n = (bytes + alignof(std::max_align_t) - 1) & ~(alignof(std::max_align_t) - 1);
    if (static_cast<std::size_t>(base_ + kReserve - next_) < n) throw std::bad_alloc();
    void* p = next_;
    next_ += n;
    return p;
  }
  void deallocate(void* p) {
    const char* c = static_cast<const char*>(p);
    if (base_ && c >= base_ && c < base_ + kReserve) return;  // arena memory goes back with its scope
    ::operator delete(p);
  }

 private:
  AddressOrderedArena() {
    void* p = mmap(nullptr, kReserve, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p != MAP_FAILED) base_ = next_ = static_cast<char*>(p);  // else: the ordinary heap (runs may differ)
  }
  char* base_ = nullptr;
  char* next_ = nullptr;
  bool active_ = false;
};

/// std::allocator's interface over the arena (stateless: every instance is the same arena).
template <class T>
struct AddressOrderedAllocator {
  using value_type = T;
  AddressOrderedAllocator() noexcept = default;
  template <class U>
  AddressOrderedAllocator(const AddressOrderedAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = AddressOrderedAllocator<U>;
  };
  T* allocate(std::size_t n) { return static_cast<T*>(AddressOrderedArena::instance().allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { AddressOrderedArena::instance().deallocate(p); }
  template <class U>
  bool operator==(const AddressOrderedAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const AddressOrderedAllocator<U>&) const noexcept { return false; }
};

}  // namespace rf::topology
