"""Petri Net Plans: executor tick time vs py_trees on equivalent trees, verification time vs
state-space size. Run: python -m benchmarks pnp.

Tick: a plan forking into n running actions (3n+2 places: 11, 101, 1001) against a py_trees
Parallel of n RUNNING leaves, and a sequence of n actions (2n+1 places) against a py_trees
Sequence with memory; both ticked in steady state in the same run. A patrol loop whose
instant actions make one transition fire every tick measures the firing path. The PetriNetPlans C++
executor is not built here: its 2.3-2.6 us per tick on its own small plans (issue 4, measured
on this machine class) is printed as a published baseline for the small-plan figure.
Verification: n independent two-place cycles (2^n reachable markings) with the bit-encoded
explorer against the same search on tuple-of-counts markings, and the whole `plan check`
(all analyses) on builder plans forking into n actions (3^n + 2 markings).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import py_trees  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from spqr.deliberation.pnp import Action, Executor, Instant, PetriNet, Registry, compile_plan  # noqa: E402
from spqr.deliberation.pnp.builder import action, build, goto, label, parallel, seq  # noqa: E402
from spqr.deliberation.pnp.statespace import _explore_counts, explore  # noqa: E402
from spqr.deliberation.pnp.verify import verify  # noqa: E402

CPP_TICK_US = 2.45       # PetriNetPlans C++ executor, its own small plans (issue 4: 2.3-2.6 us)
TICKS = 200


class Running(Action):
    """Never finishes: the steady state of a plan whose actions are all in progress."""


class RunningLeaf(py_trees.behaviour.Behaviour):
    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.RUNNING


def _registry() -> Registry:
    return Registry(default=Running)


def parallel_plan(n: int) -> PetriNet:
    return build(f"parallel{n}", parallel(*(action(f"a{i}") for i in range(n))))


def sequence_plan(n: int) -> PetriNet:
    return build(f"sequence{n}", seq(*(action(f"a{i}") for i in range(n))))


def ticker(net: PetriNet):
    ex = Executor(net, _registry())
    for _ in range(3):
        ex.tick()               # reach the steady state: everything started and running

    def run() -> None:
        for _ in range(TICKS):
            ex.tick()
    return run, ex


def tree_ticker(root: py_trees.behaviour.Behaviour):
    root.setup_with_descendants()
    root.tick_once()

    def run() -> None:
        for _ in range(TICKS):
            root.tick_once()
    return run


def tick_figures() -> list[Figure]:
    figures = []
    for n in (3, 33, 333):
        run, ex = ticker(parallel_plan(n))
        assert len(ex.active_actions) == n
        ours = measure(run, repeats=7).median / TICKS
        tree = py_trees.composites.Parallel(
            "par", py_trees.common.ParallelPolicy.SuccessOnAll(),
            [RunningLeaf(f"a{i}") for i in range(n)])
        base = measure(tree_ticker(tree), repeats=7).median / TICKS
        figures.append(Figure(f"tick parallel {len(ex.plan.place_ids)} places", ours * 1e6, "us",
                              f"py_trees Parallel {n} leaves", base * 1e6, target="<= 0.25"))
    for n in (5, 50, 500):
        run, ex = ticker(sequence_plan(n))
        ours = measure(run, repeats=7).median / TICKS
        tree = py_trees.composites.Sequence("seq", True, [RunningLeaf(f"a{i}") for i in range(n)])
        base = measure(tree_ticker(tree), repeats=7).median / TICKS
        figures.append(Figure(f"tick sequence {len(ex.plan.place_ids)} places", ours * 1e6, "us",
                              f"py_trees Sequence {n} leaves", base * 1e6, target="<= 0.25"))
    small = figures[0]
    figures.append(Figure("tick parallel 11 places", small.value, "us",
                          "PetriNetPlans C++ (published, not run here)", CPP_TICK_US,
                          target="<= 2"))
    loop = build("patrol", seq(label("top"), action("go"), action("back"), goto("top")))
    ex = Executor(loop, Registry(default=Instant))

    def run_loop() -> None:
        for _ in range(TICKS):
            ex.tick()
    firing = measure(run_loop, repeats=7).median / TICKS
    figures.append(Figure("tick patrol loop (a firing every tick)", firing * 1e6, "us",
                          "PetriNetPlans C++ (published, not run here)", CPP_TICK_US,
                          target="<= 2"))
    return figures


def toggles(n: int) -> PetriNet:
    net = PetriNet(f"toggles{n}")
    for i in range(n):
        net.add_place(f"a{i}", initial=1)
        net.add_place(f"b{i}")
        net.add_transition(f"t{i}")
        net.add_transition(f"u{i}")
        net.add_arc(f"a{i}", f"t{i}")
        net.add_arc(f"t{i}", f"b{i}")
        net.add_arc(f"b{i}", f"u{i}")
        net.add_arc(f"u{i}", f"a{i}")
    return net


def verify_figures() -> tuple[list[Figure], dict]:
    figures, sizes = [], {}
    for n in (10, 14, 17):
        plan = compile_plan(toggles(n))
        space = explore(plan)
        assert len(space) == 2 ** n
        ours = measure(lambda plan=plan: explore(plan), repeats=3, warmup=0).median
        base = measure(lambda plan=plan: _explore_counts(plan, 2_000_000, 64), repeats=1,
                       warmup=0).median
        sizes[n] = {"markings": len(space), "edges": len(space.edges), "seconds": ours}
        figures.append(Figure(f"reachability {len(space)} markings", ours * 1e3, "ms",
                              "tuple-of-counts markings", base * 1e3))
    for n in (8, 10, 11):
        net = build(f"parallel{n}", parallel(*(action(f"a{i}") for i in range(n))))
        report_ = verify(net)
        assert report_.ok
        ours = measure(lambda net=net: verify(net), repeats=3, warmup=0).median
        base = measure(lambda net=net: verify(net, counts=True), repeats=1, warmup=0).median
        sizes[f"verify parallel{n}"] = {"markings": report_.markings, "seconds": ours}
        figures.append(Figure(f"plan check {report_.markings} markings (all analyses)",
                              ours * 1e3, "ms", "tuple-of-counts markings", base * 1e3))
    return figures, sizes


def main() -> None:
    figures = tick_figures()
    verify, sizes = verify_figures()
    report("pnp", figures + verify, seed=0, extra={"state_space": sizes, "ticks_per_sample": TICKS,
                                                     "py_trees": "2.6.0"})


if __name__ == "__main__":
    main()
