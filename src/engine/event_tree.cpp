#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), leaves_(1) {
  while (leaves_ < slots) leaves_ *= 2;
  key_.assign(leaves_, key_of(kNever));
  slot_.assign(2 * leaves_, 0);
  for (int k = 0; k < leaves_; ++k) slot_[leaves_ + k] = k;
  rebuild();
}

void EventTree::rebuild() {
  for (Node n = leaves_ - 1; n >= 1; --n)
    slot_[n] = static_cast<std::uint32_t>(earlier(order_of(2 * n), order_of(2 * n + 1)));
  root_key_ = key_[slot_[1]];
}

}  // namespace knudsen::engine
