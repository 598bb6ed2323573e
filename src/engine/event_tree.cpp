#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), leaves_(1) {
  while (leaves_ < slots) leaves_ *= 2;
  node_.assign(2 * leaves_, Node{0, key_of(kNever)});
  for (int k = 0; k < leaves_; ++k) node_[leaves_ + k].slot = k;
  rebuild();
}

void EventTree::rebuild() {
  for (int n = leaves_ - 1; n >= 1; --n)
    node_[n] = node_of(earlier(order_of(node_[2 * n]), order_of(node_[2 * n + 1])));
}

}  // namespace knudsen::engine
