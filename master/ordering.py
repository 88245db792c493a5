"""The Gauss-Seidel step order, derived from the connection graph.

Rule (documented in docs/master.md):

1. Graph: an edge A -> B for every connection from an output of A to an input of B.
2. Feedback loops (strongly connected components of more than one component) are broken
   one at a time: in each loop, the component with the most incoming connections (ties:
   the first in the system file) is the loop's *head*, and the loop's connections that
   leave the head are cut. This repeats until no loop is left.
3. The remaining acyclic graph is ordered consumers first: a component steps before the
   components it reads from (ties: system-file order).

So every component reads its inputs as they were at the start of the macro step t, like
under Jacobi, except across a cut connection: the head steps first and the components
after it read the outputs of its step. For a sampled controller in a loop with a plant
(the paper's system) the controller is the head: it samples the plant and the reference
at t, and the plant then integrates [t, t + h] with the thrust computed at t.
"""

from __future__ import annotations

from master.errors import ConfigurationError
from master.system import SystemDescription


def _strongly_connected(nodes: list[str], edges: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's algorithm; components in no particular order."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    result: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in edges[node]:
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            group = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                group.append(member)
                if member == node:
                    break
            result.append(group)

    for node in nodes:
        if node not in index:
            visit(node)
    return result


def gauss_seidel_order(system: SystemDescription) -> tuple[list[str], list[tuple[str, str]]]:
    """The step order and the cut (head, component) edges, by the rule above."""
    nodes = list(system.components)
    rank = {name: i for i, name in enumerate(nodes)}
    edges: dict[str, set[str]] = {name: set() for name in nodes}
    incoming = dict.fromkeys(nodes, 0)
    for c in system.connections:
        if c.start.component != c.end.component:
            edges[c.start.component].add(c.end.component)
            incoming[c.end.component] += 1
    cut: list[tuple[str, str]] = []
    while True:
        loops = [g for g in _strongly_connected(nodes, edges) if len(g) > 1]
        if not loops:
            break
        loop = min(loops, key=lambda g: min(rank[n] for n in g))
        head = min(loop, key=lambda n: (-incoming[n], rank[n]))
        for target in sorted(edges[head] & set(loop), key=rank.get):
            edges[head].discard(target)
            cut.append((head, target))
    # consumers first: repeatedly take the first component none of whose readers is left
    readers = {name: {t for t in edges[name]} for name in nodes}
    order: list[str] = []
    left = set(nodes)
    while left:
        ready = [n for n in nodes if n in left and not (readers[n] & left)]
        order.append(ready[0])
        left.discard(ready[0])
    return order, cut


def check_order(system: SystemDescription, order: list[str]) -> list[str]:
    """``order`` if it names every component exactly once."""
    names = list(system.components)
    if sorted(order) != sorted(names) or len(set(order)) != len(order):
        raise ConfigurationError(f"step order {order} must name each component of "
                                 f"{system.source} exactly once: {names}")
    return order
