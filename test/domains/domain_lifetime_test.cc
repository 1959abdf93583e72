// A domain's model may hold references into its domain (a grid): Domain is therefore
// neither copyable nor movable, for every built-in domain type and for any plugin's
// (the deleted members are Domain's own). These are compile-time checks.
#include <doctest/doctest.h>

#include <type_traits>

#include "domains/cancer/cancer_domain.h"
#include "domains/chain/chain_domain.h"
#include "domains/file/file_domain.h"
#include "domains/mountain_car/mountain_car_domain.h"
#include "domains/navigation/navigation_domain.h"
#include "domains/toy/toy_domain.h"

namespace rdfl {
namespace {

template <class D>
constexpr bool kPinned = !std::is_copy_constructible_v<D> && !std::is_copy_assignable_v<D> &&
                         !std::is_move_constructible_v<D> && !std::is_move_assignable_v<D>;

static_assert(kPinned<Domain>);
static_assert(kPinned<ToyDomain>);
static_assert(kPinned<CancerDomain>);
static_assert(kPinned<SlipperyRingDomain>);
static_assert(kPinned<AggregatedRingDomain>);
static_assert(kPinned<FileDomain>);
static_assert(kPinned<MountainCarDomain>);
static_assert(kPinned<NavigationDomain>);

}  // namespace

TEST_CASE("domains are neither copyable nor movable (static_asserts in this file)") {
  CHECK(kPinned<Domain>);
}

}  // namespace rdfl
