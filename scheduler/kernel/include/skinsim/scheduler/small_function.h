// A move-only type-erased callable with an inline buffer, so that scheduling an event whose
// callback captures a few pointers or numbers allocates nothing. Callables larger than the
// buffer (or not nothrow-movable) are kept on the heap instead.
#pragma once

#include <cstddef>
#include <functional>
#include <new>
#include <type_traits>
#include <utility>

namespace skinsim::scheduler {

template <class Signature, std::size_t kBufferBytes = 48>
class SmallFunction;

template <class R, class... Args, std::size_t kBufferBytes>
class SmallFunction<R(Args...), kBufferBytes> {
 public:
  SmallFunction() = default;
  SmallFunction(std::nullptr_t) {}

  // Wraps any callable invocable as R(Args...).
  template <class F>
  requires(!std::is_same_v<std::remove_cvref_t<F>, SmallFunction> &&
           std::is_invocable_r_v<R, std::remove_cvref_t<F>&, Args...>)
      SmallFunction(F&& f) {  // NOLINT(google-explicit-constructor): used like std::function
    using Fn = std::remove_cvref_t<F>;
    if constexpr (fits_inline<Fn>()) {
      ::new (static_cast<void*>(buffer_)) Fn(std::forward<F>(f));
      vtable_ = &kInlineTable<Fn>;
    } else {
      *reinterpret_cast<Fn**>(buffer_) = new Fn(std::forward<F>(f));
      vtable_ = &kHeapTable<Fn>;
    }
  }

  SmallFunction(SmallFunction&& other) noexcept { take(other); }
  SmallFunction& operator=(SmallFunction&& other) noexcept {
    if (this != &other) {
      reset();
      take(other);
    }
    return *this;
  }
  SmallFunction(const SmallFunction&) = delete;
  SmallFunction& operator=(const SmallFunction&) = delete;
  ~SmallFunction() { reset(); }

  // Calls the stored callable; precondition: not empty.
  R operator()(Args... args) { return vtable_->invoke(buffer_, std::forward<Args>(args)...); }
  explicit operator bool() const { return vtable_ != nullptr; }
  // Destroys the stored callable (and what it captured).
  void reset() {
    if (vtable_) vtable_->destroy(buffer_);
    vtable_ = nullptr;
  }
  // True when the callable lives in the inline buffer (no heap allocation).
  bool is_inline() const { return vtable_ && vtable_->is_inline; }

  // Whether a callable of type Fn is stored without a heap allocation.
  template <class Fn>
  static constexpr bool fits_inline() {
    return sizeof(Fn) <= kBufferBytes && alignof(Fn) <= alignof(std::max_align_t) &&
           std::is_nothrow_move_constructible_v<Fn>;
  }

 private:
  struct VTable {
    R (*invoke)(void*, Args&&...);
    void (*move)(void* dst, void* src) noexcept;  // move-constructs dst from src, destroys src
    void (*destroy)(void*) noexcept;
    bool is_inline;
  };

  template <class Fn>
  static constexpr VTable kInlineTable{[](void* p, Args&&... a) -> R {
                                         return std::invoke(*static_cast<Fn*>(p),
                                                            std::forward<Args>(a)...);
                                       },
                                       [](void* dst, void* src) noexcept {
                                         ::new (dst) Fn(std::move(*static_cast<Fn*>(src)));
                                         static_cast<Fn*>(src)->~Fn();
                                       },
                                       [](void* p) noexcept { static_cast<Fn*>(p)->~Fn(); }, true};

  template <class Fn>
  static constexpr VTable kHeapTable{
      [](void* p, Args&&... a) -> R {
        return std::invoke(**static_cast<Fn**>(p), std::forward<Args>(a)...);
      },
      [](void* dst, void* src) noexcept { *static_cast<Fn**>(dst) = *static_cast<Fn**>(src); },
      [](void* p) noexcept { delete *static_cast<Fn**>(p); }, false};

  // Moves other's callable into this (empty) object and leaves other empty.
  void take(SmallFunction& other) noexcept {
    if (other.vtable_) {
      other.vtable_->move(buffer_, other.buffer_);
      vtable_ = other.vtable_;
      other.vtable_ = nullptr;
    }
  }

  alignas(std::max_align_t) unsigned char buffer_[kBufferBytes];
  const VTable* vtable_ = nullptr;
};

}  // namespace skinsim::scheduler
