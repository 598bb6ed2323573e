#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), leaves_(1) {
  while (leaves_ < slots) leaves_ *= 2;
  key_.assign(2 * leaves_, key_of(kNever));
  slot_.assign(2 * leaves_, 0);
  for (int k = 0; k < leaves_; ++k) slot_[leaves_ + k] = k;
  rebuild();
}

void EventTree::rebuild() {
  for (int n = leaves_ - 1; n >= 1; --n) store(n, earlier(order_of(2 * n), order_of(2 * n + 1)));
}

}  // namespace knudsen::engine
