#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), top_(1) {
  const unsigned blocks = (slots + kBlock - 1) / kBlock;
  while (top_ < blocks) top_ *= 2;
  time_.assign(static_cast<std::size_t>(blocks) * kBlock, kNever);
  first_.assign(blocks, 0);
  // Leaves of the tree beyond the last block: +inf in a block beyond every real one, so that
  // they never win a tie.
  key_.assign(2 * top_, key_of(kNever));
  slot_.assign(2 * top_, top_);
  rebuild();
}

void EventTree::rebuild() {
  for (unsigned b = 0; b < first_.size(); ++b) store(top_ + b, scan(b));
  for (unsigned n = top_ - 1; n >= 1; --n) store(n, earlier(order_of(2 * n), order_of(2 * n + 1)));
}

void EventTree::settle_blocks(unsigned b, unsigned c) {
  for (unsigned j = b; j <= c; ++j) store(top_ + j, scan(j));
  for (unsigned j = b; j <= c; ++j) walk(top_ + j);
}

}  // namespace knudsen::engine
