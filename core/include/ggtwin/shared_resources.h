// What several plugins of one rig share, by name: one USB connection behind the
// Kinova arm and gripper plugins, say (ros2_control's "system" idea). The rig owns the
// store and hands it to every plugin it configures; an entry lives while a plugin
// holds it: the first plugin to ask opens it, the last to let go closes it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>

#include "ggtwin/error.h"

namespace ggtwin {

class SharedResources {
 public:
  // The live entry `name`, or the one `open` makes. An entry of another type under the
  // same name is a ConfigError. The store must outlive every holder: the last one to
  // let go removes the entry, so that nothing of it (such as the control block, made in
  // the plugin library that opened it) outlives that library.
  template <class T>
  std::shared_ptr<T> acquire(const std::string& name,
                             const std::function<std::shared_ptr<T>()>& open) {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(name);
    if (it != entries_.end()) {
      if (it->second.type != std::type_index(typeid(T)))
        throw ConfigError("shared resource '" + name + "' is held with another type");
      if (std::shared_ptr<void> held = it->second.item.lock())
        return std::static_pointer_cast<T>(held);
    }
    std::shared_ptr<T> made = open();
    T* raw = made.get();
    std::shared_ptr<T> handle(raw, [this, name, made](T*) mutable {
      std::lock_guard relock(mutex_);
      // Only its own entry: another may have taken the name while this one was dying.
      const auto mine = entries_.find(name);
      if (mine != entries_.end() && mine->second.item.expired()) entries_.erase(mine);
      made.reset();
    });
    entries_.insert_or_assign(name, Entry{handle, std::type_index(typeid(T))});
    return handle;
  }

 private:
  struct Entry {
    std::weak_ptr<void> item;
    std::type_index type;
  };
  std::recursive_mutex mutex_;  // the last holder may let go inside acquire()
  std::map<std::string, Entry> entries_;
};

}  // namespace ggtwin
