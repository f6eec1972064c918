// A rig's shared resources: the first plugin to ask opens an entry, later ones get the
// same, it closes when the last lets go, and a name held with another type is refused.
#include "ggtwin/shared_resources.h"

#include <gtest/gtest.h>

#include <string>

namespace ggtwin {
namespace {

TEST(SharedResources, OpenedByTheFirstAskerAndClosedWithTheLastHolder) {
  SharedResources store;
  int opened = 0;
  const auto open = [&] {
    ++opened;
    return std::make_shared<std::string>("connection " + std::to_string(opened));
  };
  auto a = store.acquire<std::string>("usb", open);
  auto b = store.acquire<std::string>("usb", open);
  EXPECT_EQ(a, b);
  EXPECT_EQ(opened, 1);
  auto other = store.acquire<std::string>("other", open);
  EXPECT_NE(other, a);
  EXPECT_EQ(opened, 2);
  a.reset();
  b.reset();
  const auto again = store.acquire<std::string>("usb", open);
  EXPECT_EQ(*again, "connection 3");
}

TEST(SharedResources, ANameHeldWithAnotherTypeIsRefused) {
  SharedResources store;
  const auto held = store.acquire<int>("usb", [] { return std::make_shared<int>(7); });
  EXPECT_THROW(store.acquire<double>("usb", [] { return std::make_shared<double>(1.0); }),
               ConfigError);
  EXPECT_EQ(*store.acquire<int>("usb", [] { return std::make_shared<int>(8); }), 7);
}

TEST(SharedResources, AFailedOpenLeavesNothingBehind) {
  SharedResources store;
  EXPECT_THROW(
      store.acquire<int>("usb", []() -> std::shared_ptr<int> { throw InputError("no arm"); }),
      InputError);
  EXPECT_EQ(*store.acquire<int>("usb", [] { return std::make_shared<int>(3); }), 3);
}

}  // namespace
}  // namespace ggtwin
