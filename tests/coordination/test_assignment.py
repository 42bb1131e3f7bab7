"""Assignment: the seed's ordered greedy, tie-breaking, hysteresis, the Hungarian optimum."""

from hypothesis import given
from hypothesis import strategies as st

from spqr.coordination import Bid, Role, greedy, optimal, total_utility
from spqr.coordination.roles import DEFAULT_ORDER, ROLES, parse_order

G, S, D, U = Role.GOALKEEPER, Role.STRIKER, Role.DEFENDER, Role.SUPPORTER


def bid(player, keeper, striker, defender, supporter, role=Role.NONE):
    return Bid(player, (keeper, striker, defender, supporter), role)


def test_most_important_role_goes_to_the_best_robot_then_the_next():
    bids = [bid(1, 9, 1, 1, 1), bid(2, 1, 8, 5, 5), bid(3, 1, 6, 7, 2), bid(4, 1, 7, 2, 3)]
    assert greedy(bids, DEFAULT_ORDER) == {1: G, 2: S, 3: D, 4: U}


def test_fixed_goalkeeper_stays_player_one_even_with_a_lower_keeper_utility():
    bids = [bid(1, 1, 9, 9, 9), bid(2, 9, 1, 1, 1), bid(3, 9, 2, 1, 1)]
    assert greedy(bids, DEFAULT_ORDER)[1] is G
    dynamic = greedy(bids, DEFAULT_ORDER, keeper_fixed=False)
    assert dynamic[2] is G and dynamic[1] is S


def test_without_player_one_nobody_else_keeps_goal_when_the_keeper_is_fixed():
    assert G not in greedy([bid(2, 9, 5, 5, 5), bid(3, 9, 4, 4, 4)], DEFAULT_ORDER).values()


def test_equal_utilities_go_to_the_lower_number_whatever_the_bid_order():
    bids = [bid(4, 1, 5, 5, 5), bid(2, 1, 5, 5, 5), bid(3, 1, 5, 5, 5)]
    assert greedy(bids, DEFAULT_ORDER) == greedy(bids[::-1], DEFAULT_ORDER) == {2: S, 3: D, 4: U}


def test_hysteresis_keeps_the_current_striker_against_a_slightly_better_bid():
    bids = [bid(2, 1, 5000, 10, 10, role=S), bid(3, 1, 5400, 10, 10, role=D)]
    assert greedy(bids, DEFAULT_ORDER, hysteresis=1000)[2] is S
    assert greedy(bids, DEFAULT_ORDER, hysteresis=0)[3] is S


def test_hysteresis_yields_to_a_clearly_better_bid():
    bids = [bid(2, 1, 5000, 10, 10, role=S), bid(3, 1, 6500, 10, 10, role=D)]
    assert greedy(bids, DEFAULT_ORDER, hysteresis=1000)[3] is S


def test_unable_robots_get_no_role_and_the_least_important_role_is_dropped():
    bids = [bid(1, 9, 1, 1, 1), bid(2, 0, 0, 0, 0), bid(3, 1, 5, 6, 7)]
    assert greedy(bids, DEFAULT_ORDER) == {1: G, 2: Role.NONE, 3: S}


def test_the_order_is_the_policy():
    bids = [bid(2, 1, 5, 9, 1), bid(3, 1, 4, 1, 9)]
    order = parse_order(["goalkeeper", "defender", "striker", "supporter"])
    assert greedy(bids, order) == {2: D, 3: S}


def test_greedy_can_lose_utility_the_hungarian_method_finds():
    # 2 is the best striker by a little but the only good defender: greedy takes it anyway.
    bids = [bid(2, 1, 9000, 8000, 100), bid(3, 1, 8500, 1000, 100), bid(4, 1, 100, 100, 5000)]
    g, h = greedy(bids, DEFAULT_ORDER), optimal(bids, DEFAULT_ORDER)
    assert g == {2: S, 3: D, 4: U} and h == {2: D, 3: S, 4: U}
    assert total_utility(bids, g) == 15000 and total_utility(bids, h) == 21500


def test_greedy_equals_the_optimum_when_each_robot_is_best_at_a_different_role():
    bids = [bid(1, 9, 1, 1, 1), bid(2, 1, 9, 2, 2), bid(3, 1, 2, 9, 2), bid(4, 1, 2, 2, 9)]
    assert greedy(bids, DEFAULT_ORDER) == optimal(bids, DEFAULT_ORDER)


def test_optimum_fills_the_same_roles_as_greedy_when_robots_are_short():
    bids = [bid(2, 1, 10, 10, 9000), bid(3, 1, 10, 10, 8000)]
    assert set(optimal(bids, DEFAULT_ORDER).values()) == set(greedy(bids, DEFAULT_ORDER).values()) == {S, D}


def test_fixed_roles_give_each_able_robot_its_numbers_role_whatever_the_utilities():
    from spqr.coordination.assignment import by_number

    bids = [bid(1, 1, 9, 9, 9), bid(2, 9, 1, 1, 1), bid(3, 1, 9, 1, 1), bid(4, 0, 0, 0, 0)]
    assert by_number(bids) == {1: G, 2: S, 3: D, 4: Role.NONE}
    assert greedy(bids, DEFAULT_ORDER) != by_number(bids)


def test_the_vacant_role_is_the_most_important_one_nobody_holds():
    from spqr.coordination.assignment import vacant

    others = {1: Role.GOALKEEPER, 3: Role.STRIKER, 4: Role.DEFENDER, 2: Role.NONE}
    assert vacant(others, 2, DEFAULT_ORDER) is Role.SUPPORTER
    assert vacant({2: Role.STRIKER, 3: Role.DEFENDER, 1: Role.NONE}, 1, DEFAULT_ORDER) \
        is Role.GOALKEEPER                                      # a fixed keeper: only the goal
    assert vacant({1: Role.GOALKEEPER, 2: Role.STRIKER, 4: Role.NONE}, 4, DEFAULT_ORDER) \
        is Role.DEFENDER
    assert vacant({2: Role.STRIKER, 4: Role.NONE}, 4, DEFAULT_ORDER, keeper_fixed=False) \
        is Role.GOALKEEPER
    assert vacant({1: Role.GOALKEEPER, 2: Role.NONE, 3: Role.DEFENDER}, 2, DEFAULT_ORDER,
                  dynamic_roles=False) is Role.STRIKER          # fixed roles: its number's
    full = {1: Role.GOALKEEPER, 2: Role.STRIKER, 3: Role.DEFENDER, 4: Role.SUPPORTER}
    assert vacant(full | {5: Role.NONE}, 5, DEFAULT_ORDER) is Role.NONE


BIDS = st.lists(st.tuples(st.lists(st.integers(0, 4), min_size=4, max_size=4),
                          st.sampled_from([Role.NONE, G, S, D, U])),
                min_size=0, max_size=5)


@given(BIDS, st.integers(0, 3), st.booleans())
def test_greedy_gives_each_role_to_the_highest_bid_with_hysteresis_then_the_lower_number(
        rows, hysteresis, keeper_fixed):
    bids = [Bid(player, tuple(u), role) for player, (u, role) in enumerate(rows, 1)]
    got = greedy(bids, DEFAULT_ORDER, hysteresis, keeper_fixed)
    free = [b for b in bids if any(b.utilities)]
    expected = {}
    roles = list(DEFAULT_ORDER)
    if keeper_fixed:
        expected = {b.player: G for b in free if b.player == 1}
        free = [b for b in free if b.player != 1]
        roles.remove(G)
    for role in roles[:len(free)]:
        i = ROLES.index(role)
        best = max(free, key=lambda b: (b.utilities[i] + (hysteresis if b.role is role else 0),
                                        -b.player))
        expected[best.player] = role
        free.remove(best)
    assert got == {b.player: expected.get(b.player, Role.NONE) for b in bids}
