"""Printing a tree the way Weka's J48 prints it.

::

    J48 pruned tree
    ------------------

    petalwidth <= 0.6: Iris-setosa (50.0)
    petalwidth > 0.6
    |   petalwidth <= 1.7
    |   |   petallength <= 4.9: Iris-versicolor (48.0/1.0)
    ...

    Number of Leaves  : 	5

    Size of the tree : 	9

A leaf shows its class and, in brackets, the weight of the training cases that
reach it and, after a slash, the weight of those it misclassifies (omitted when
0).  Thresholds are printed as Weka's ``Utils.doubleToString(x, 6)`` does, weights rounded to 2.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from decimal import ROUND_HALF_UP, Decimal, localcontext

from .criteria import SMALL
from .node import Node

MICRO = Decimal("0.000001")


def format_value(value: float) -> str:
    """A threshold or category as J48 prints it: Weka's ``Utils.doubleToString(value, 6)``.

    That is ``java.text.DecimalFormat`` with at most 6 decimals, no grouping and
    ``RoundingMode.HALF_UP`` applied to the double's shortest decimal digits (Java's
    ``Double.toString`` digits, which Python's ``repr`` shares): 5e-07 prints as 0.000001
    and 0.0078125 as 0.007813; a negative value that rounds to zero prints as -0.
    """
    with localcontext() as context:
        context.prec = 800  # enough for every digit of any finite double
        rounded = Decimal(repr(float(value))).quantize(MICRO, rounding=ROUND_HALF_UP)
    return f"{rounded:f}".rstrip("0").rstrip(".")


def format_weight(weight: float) -> str:
    """A weight rounded half up to 2 decimals and printed as Java prints a double (``48.0``)."""
    return repr(math.floor(weight * 100 + 0.5) / 100)


def leaf_label(leaf: Node, parent: Node | None, class_names: Sequence[str]) -> str:
    """``class (N/E)``; an empty leaf shows the class it predicts, its parent's majority class."""
    predicted = parent.majority_class if leaf.is_empty and parent is not None else leaf.majority_class
    label = f"{class_names[predicted]} ({format_weight(leaf.total_weight)}"
    if leaf.training_errors > SMALL:
        label += f"/{format_weight(leaf.training_errors)}"
    return label + ")"


def branch_condition(node: Node, branch: int, feature_names: Sequence[str], category_names: dict) -> str:
    """``name <= t``, ``name > t`` or ``name = value`` for one branch of the node's test."""
    split = node.split
    name = feature_names[split.feature]
    if split.nominal:
        names = category_names.get(split.feature)
        value = names[branch] if names is not None else format_value(split.categories[branch])
        return f"{name} = {value}"
    return f"{name} {'<=' if branch == 0 else '>'} {format_value(split.threshold)}"


def tree_lines(node: Node, depth: int, feature_names, class_names, category_names) -> list[str]:
    """One line per branch below ``node``, indented by ``|   `` per level (J48's ``dumpTree``)."""
    lines = []
    for branch, child in enumerate(node.children):
        line = "|   " * depth + branch_condition(node, branch, feature_names, category_names)
        if child.is_leaf:
            lines.append(f"{line}: {leaf_label(child, node, class_names)}")
        else:
            lines.append(line)
            lines.extend(tree_lines(child, depth + 1, feature_names, class_names, category_names))
    return lines


def export_text(
    root: Node,
    feature_names: Sequence[str],
    class_names: Sequence[str],
    category_names: dict | None = None,
    pruned: bool = True,
) -> str:
    """The whole J48 printout: header, tree, number of leaves and size of the tree.

    Parameters
    ----------
    root : Node
    feature_names : sequence of str
        One name per column of X.
    class_names : sequence of str
        One name per class index.
    category_names : dict, optional
        ``{feature: names}`` with one name per category of a nominal feature, in
        the order of its sorted category values.  Other nominal features print
        their category values.
    pruned : bool
        Say "pruned" or "unpruned" in the header, as J48 does.

    Returns
    -------
    str
    """
    category_names = {} if category_names is None else category_names
    if root.is_leaf:
        body = f": {leaf_label(root, None, class_names)}"
    else:
        body = "\n" + "\n".join(tree_lines(root, 0, feature_names, class_names, category_names))
    header = f"J48 {'pruned' if pruned else 'unpruned'} tree\n------------------\n"
    footer = f"\n\nNumber of Leaves  : \t{root.n_leaves}\n\nSize of the tree : \t{root.size}\n"
    return header + body + footer
