// Values computed once per key and shared read-only, for a caller that asks for the same
// inputs many times (a study's cases). Owned by that caller, never process-wide: the
// models keep no caches of their own (docs/architecture.md, "Model and data").
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace skinsim {

template <class T>
class OnceMap {
 public:
  // The value for `key`: make() now, or the one made before for the same key. A thread
  // asking for a key being made waits for it; a make() that throws leaves none, so the
  // next caller tries again (and throws again for bad input).
  template <class Make>
  std::shared_ptr<const T> get(const std::string& key, Make&& make) {
    std::shared_ptr<Entry> entry;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto& slot = entries_[key];
      if (!slot) slot = std::make_shared<Entry>();
      entry = slot;
    }
    std::lock_guard<std::mutex> lock(entry->mutex);
    if (!entry->value) entry->value = std::make_shared<const T>(make());
    return entry->value;
  }

 private:
  struct Entry {
    std::mutex mutex;  // held while making
    std::shared_ptr<const T> value;
  };
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
};

}  // namespace skinsim
