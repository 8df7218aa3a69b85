#pragma once
// Lifetimes in the types: an object built on a model or on Contacts (every task, constraint, Contacts,
// InverseDynamics) takes it as a SharedRef, a reference that shares the ownership, so it cannot outlive what
// it references: a stack may keep a task after the caller dropped the model, and the model lives on.
// A SharedRef is made from a std::shared_ptr (mot::model::loadModel returns one;
// std::make_shared<mot::force::Contacts>(model, links)); an object that no shared_ptr owns does not convert,
// so it is refused by the compiler instead of being referenced and left to dangle.
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace mot {

/// A reference to a T that shares its ownership: never null (a null shared_ptr throws
/// std::invalid_argument where it is converted), and usable wherever a T& is (as std::reference_wrapper).
template <class T>
class SharedRef {
 public:
  template <class U, class = std::enable_if_t<std::is_convertible_v<U*, T*>>>
  SharedRef(std::shared_ptr<U> owner)  // NOLINT(google-explicit-constructor): a shared_ptr is the way in
      : owner_(std::move(owner)) {
    if (!owner_)
      throw std::invalid_argument("a null std::shared_ptr (None in Python) was given where a model or Contacts "
                                  "is required");
  }
  template <class U, class = std::enable_if_t<std::is_convertible_v<U*, T*>>>
  SharedRef(const SharedRef<U>& other) : owner_(other.ptr()) {}  // NOLINT(google-explicit-constructor)

  T& get() const { return *owner_; }
  T& operator*() const { return *owner_; }
  T* operator->() const { return owner_.get(); }
  operator T&() const { return *owner_; }  // NOLINT(google-explicit-constructor): a reference that owns
  /// The shared ownership itself (to keep it, or hand it on).
  const std::shared_ptr<T>& ptr() const { return owner_; }

 private:
  std::shared_ptr<T> owner_;
};

}  // namespace mot
