"""Iteration and higher-order procedures: for, foreach, map, filter, reduce, cascade...

As UCBLogo's library (and MicroWorlds' `dotimes`, `dolist`), written once as stepwise
primitives (`runs=`): each instruction list or template is yielded, so in a process `wait`
works inside (`foreach [1 2 3] [fd ? wait 1]`). `for`, `foreach`, `dotimes`, `dolist`,
`do.while` and `do.until` run their instructions as `repeat` does: `output` and `stop` in
them leave the procedure that runs the loop, as UCBLogo's macros do. Templates are run by
`templates.run_template`.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

from ...errors import LogoError
from ...language.values import Value, format_value, show_form
from ...language.waiting import EVERY_INPUT, LAST_INPUT
from ..operators import op_add
from ..ports import Runtime
from . import Steps, doesnt_like, primitive
from .lists import sentence
from .logic import truth
from .math import integer, number
from .templates import TemplateLoop, bind, run_template, unbind

_FIRST_VALUE = ("?1",)  # cascade's final template when none is given


def sequence(name: str, value: Value) -> tuple | str:
    """Gives what a loop goes through: a list, or a word as its characters."""
    if type(value) is tuple or type(value) is str:
        return value
    return format_value(value)


def _instructions(name: str, value: Value) -> tuple:
    if type(value) is tuple:
        return value
    raise doesnt_like(name, value)


def _variable(name: str, control: Value, least: int, most: int) -> tuple[str, tuple]:
    """Checks a control list `[name ...]`: gives the variable's name and the list."""
    if type(control) is not tuple or not least <= len(control) <= most:
        raise doesnt_like(name, control)
    variable = control[0]
    if type(variable) is tuple or variable == "":
        raise doesnt_like(name, control)
    return str(variable).lower(), control


def evaluate(name: str, item: Value) -> Steps:
    """The value of one item of a control list, run as UCBLogo's `for` runs it: a number
    as it is, a word (`:n`) or a list (`[:n + 1]`) run as an expression."""
    if type(item) is int or type(item) is float:
        return item
    value = yield (item if type(item) is tuple else (item,))
    if value is None:
        raise LogoError("didnt_output", name=show_form(item), caller=name)
    return value


def _output(name: str, template: Value, value: Value | None) -> Value:
    if value is None:
        shown = template if type(template) is str else show_form(template)
        raise LogoError("didnt_output", name=shown, caller=name)
    return value


def _lockstep(name: str, lists: tuple) -> tuple[tuple[tuple | str, ...], int]:
    """The lists (or words) a template goes through together, and how many items each has."""
    if not lists:
        raise LogoError("not_enough_inputs", name=name)
    sequences = tuple(sequence(name, value) for value in lists)
    length = len(sequences[0])
    for value in sequences[1:]:
        if len(value) != length:
            raise doesnt_like(name, value)
    return sequences, length


@primitive("for", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(1,))
def for_(runtime: Runtime, control: Value, instructions: Value) -> Steps:
    """for [var start end], for [var start end step] [instructions]: run the instructions
    with var set to start, then start + step, ... as long as it has not passed end. The step
    is 1 (-1 when end is below start) unless given; numbers may be decimal."""
    name, control = _variable("for", control, 3, 4)
    body = _instructions("for", instructions)
    start = number("for", (yield from evaluate("for", control[1])))
    end = number("for", (yield from evaluate("for", control[2])))
    if len(control) == 4:
        step = number("for", (yield from evaluate("for", control[3])))
        if step == 0:
            raise doesnt_like("for", control[3])  # UCBLogo loops for ever
    else:
        step = 1 if start <= end else -1
    binding = bind(runtime, name, start)
    variables = runtime.variables
    try:
        current = start
        while (current >= end) if step < 0 else (current <= end):
            variables[name] = current
            runtime.check_result((yield body))
            current = op_add(current, step)
    finally:
        unbind(runtime, binding)


@primitive("dotimes", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(1,))
def dotimes(runtime: Runtime, control: Value, instructions: Value) -> Steps:
    """dotimes [var n] [instructions]: run the instructions n times, var counting 0, 1, ...
    n - 1 (MicroWorlds)."""
    name, control = _variable("dotimes", control, 2, 2)
    body = _instructions("dotimes", instructions)
    times = integer("dotimes", (yield from evaluate("dotimes", control[1])))
    binding = bind(runtime, name, 0)
    variables = runtime.variables
    try:
        for counter in range(times):
            variables[name] = counter
            runtime.check_result((yield body))
    finally:
        unbind(runtime, binding)


@primitive("dolist", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(1,))
def dolist(runtime: Runtime, control: Value, instructions: Value) -> Steps:
    """dolist [var list] [instructions]: run the instructions once for each item of the
    list, var being the item (MicroWorlds). The list may be written there or be `:name`."""
    name, control = _variable("dolist", control, 2, 2)
    body = _instructions("dolist", instructions)
    items = control[1]
    if type(items) is not tuple:
        items = sequence("dolist", (yield from evaluate("dolist", items)))
    binding = bind(runtime, name, ())
    variables = runtime.variables
    try:
        for item in items:
            variables[name] = item
            runtime.check_result((yield body))
    finally:
        unbind(runtime, binding)


@primitive("do.while", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(0, 1))
def do_while(runtime: Runtime, instructions: Value, condition: Value) -> Steps:
    """do.while [instructions] [condition]: run the instructions, then again as long as
    the condition is true (they run at least once)."""
    body, test = _instructions("do.while", instructions), _instructions("do.while", condition)
    runtime.check_result((yield body))
    while truth((yield test), "do.while"):
        runtime.check_result((yield body))


@primitive("do.until", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(0, 1))
def do_until(runtime: Runtime, instructions: Value, condition: Value) -> Steps:
    """do.until [instructions] [condition]: run the instructions, then again until the
    condition is true (they run at least once)."""
    body, test = _instructions("do.until", instructions), _instructions("do.until", condition)
    runtime.check_result((yield body))
    while not truth((yield test), "do.until"):
        runtime.check_result((yield body))


@primitive("foreach", arity=(2, 2, -1), outputs=False, needs_runtime=True, runs=(LAST_INPUT,))
def foreach(runtime: Runtime, *inputs: Value) -> Steps:
    """foreach list [template], (foreach list1 list2 ... [template]): run the template for
    each item (? the item, # its number), or the items of the lists side by side (?1, ?2)."""
    *lists, template = inputs
    sequences, length = _lockstep("foreach", tuple(lists))
    loop = TemplateLoop(runtime, "foreach", template, len(sequences))
    steps = enumerate(_side_by_side(sequences, length), 1)
    yield from loop.run_each(steps, sequences, runtime.check_result)


def _side_by_side(sequences: tuple, length: int) -> Any:
    """The values of each step: the items at one place of every list."""
    if len(sequences) == 1:
        return ((item,) for item in sequences[0])
    return zip(*sequences)  # noqa: B905 - the lengths are checked by _lockstep


def _mapped(runtime: Runtime, name: str, template: Value, lists: tuple) -> Steps:
    """The outputs of a template on the items of the lists, in order (for map, map.se)."""
    sequences, length = _lockstep(name, lists)
    results: list[Value] = []

    def take(result: Value | None) -> None:
        results.append(result if result is not None else _output(name, template, result))

    loop = TemplateLoop(runtime, name, template, len(sequences))
    yield from loop.run_each(enumerate(_side_by_side(sequences, length), 1), sequences, take)
    return results, sequences[0]


@primitive("map", arity=(2, 2, -1), needs_runtime=True, runs=(0,))
def map_(runtime: Runtime, template: Value, *lists: Value) -> Steps:
    """map [template] list, (map [template] list1 list2 ...): the list of what the template
    outputs for each item (or the items side by side). For a word, a word."""
    results, first = yield from _mapped(runtime, "map", template, lists)
    if type(first) is tuple:
        return tuple(results)
    for result in results:
        if type(result) is tuple:
            raise doesnt_like("map", result)
    return "".join(format_value(result) for result in results)


@primitive("map.se", arity=(2, 2, -1), needs_runtime=True, runs=(0,))
def map_se(runtime: Runtime, template: Value, *lists: Value) -> Steps:
    """map.se [template] list: the sentence of what the template outputs for each item
    (lists are joined, words are items)."""
    results, _first = yield from _mapped(runtime, "map.se", template, lists)
    return sentence(*results)


def _passing(runtime: Runtime, name: str, template: Value, items: Any, first_only: bool) -> Steps:
    """The items for which the template outputs true (for filter; for find, the first)."""
    verdicts: list[bool] = []

    def take(result: Value | None) -> bool:
        verdicts.append(truth(_output(name, template, result), name))
        return first_only and verdicts[-1]

    steps = ((number, (item,)) for number, item in enumerate(items, 1))
    loop = TemplateLoop(runtime, name, template, 1)
    yield from loop.run_each(steps, (items,), take)
    return [item for item, keep in zip(items, verdicts) if keep]  # noqa: B905 - fewer at a find


@primitive("filter", arity=(2, 2, 2), needs_runtime=True, runs=(0,))
def filter_(runtime: Runtime, template: Value, data: Value) -> Steps:
    """filter [template] list: the items for which the template outputs true (for a word,
    the word of those characters)."""
    items = sequence("filter", data)
    kept = yield from _passing(runtime, "filter", template, items, first_only=False)
    return tuple(kept) if type(items) is tuple else "".join(kept)


@primitive("find", arity=(2, 2, 2), needs_runtime=True, runs=(0,))
def find(runtime: Runtime, template: Value, data: Value) -> Steps:
    """find [template] list: the first item for which the template outputs true, or []."""
    items = sequence("find", data)
    found = yield from _passing(runtime, "find", template, items, first_only=True)
    return found[0] if found else ()


@primitive("reduce", arity=(2, 2, 2), needs_runtime=True, runs=(0,))
def reduce(runtime: Runtime, template: Value, data: Value) -> Steps:
    """reduce [template] list: combine the items two at a time from the right:
    reduce "sum [1 2 3] is sum 1 (sum 2 3). One item is itself."""
    items = sequence("reduce", data)
    if not items:
        raise doesnt_like("reduce", data)
    result = items[-1]
    for item in reversed(items[:-1]):
        combined = yield from run_template(runtime, "reduce", template, (item, result))
        result = _output("reduce", template, combined)
    return result


@primitive("crossmap", arity=(2, 2, -1), needs_runtime=True, runs=(0,))
def crossmap(runtime: Runtime, template: Value, *lists: Value) -> Steps:
    """crossmap [template] [list1 list2 ...], (crossmap [template] list1 list2 ...): what the
    template outputs for every choice of one item from each list, the first list slowest."""
    if len(lists) == 1:
        if type(lists[0]) is not tuple:
            raise doesnt_like("crossmap", lists[0])
        lists = lists[0]
    sequences = [sequence("crossmap", value) for value in lists]
    results = []
    for values in itertools.product(*sequences):
        # no `#` here, as in UCBLogo's crossmap: # is then repcount
        result = yield from run_template(runtime, "crossmap", template, values)
        results.append(_output("crossmap", template, result))
    return tuple(results)


def _cascade(runtime: Runtime, name: str, limit: Value, inputs: tuple) -> Steps:
    if len(inputs) < 2:
        raise LogoError("not_enough_inputs", name=name)
    final: Value = _FIRST_VALUE
    if len(inputs) % 2:
        *inputs_list, final = inputs
        inputs = tuple(inputs_list)
    templates, values = inputs[0::2], tuple(inputs[1::2])
    count = None
    if type(limit) is not tuple:
        count = number(name, limit)
        if not 0 <= count < math.inf:  # NaN too
            raise doesnt_like(name, limit)
    step = 1
    while True:
        if count is not None:
            if step > int(count):
                break
        else:
            done = yield from run_template(runtime, name, limit, values, number=step)
            if truth(_output(name, limit, done), name):
                break
        new_values = []
        for template in templates:
            result = yield from run_template(runtime, name, template, values, number=step)
            new_values.append(_output(name, template, result))
        values = tuple(new_values)
        step += 1
    result = yield from run_template(runtime, name, final, values, number=step)
    return _output(name, final, result)


@primitive("cascade", arity=(3, 3, -1), needs_runtime=True, runs=(EVERY_INPUT,))
def cascade(runtime: Runtime, limit: Value, *inputs: Value) -> Steps:
    """cascade n [template] start, (cascade end-test t1 start1 t2 start2 ... [final]): apply
    the template to the value n times, or until the end test is true (each template gets
    every value: ?1, ?2...); outputs the first value, or what the final template makes."""
    return (yield from _cascade(runtime, "cascade", limit, inputs))


@primitive("cascade.2", arity=(5, 5, -1), needs_runtime=True, runs=(EVERY_INPUT,))
def cascade_2(runtime: Runtime, limit: Value, *inputs: Value) -> Steps:
    """cascade.2 end-test t1 start1 t2 start2: cascade with two values by default."""
    return (yield from _cascade(runtime, "cascade.2", limit, inputs))


@primitive("transfer", arity=(3, 3, 3), needs_runtime=True, runs=(0, 1))
def transfer(runtime: Runtime, limit: Value, template: Value, inbasket: Value) -> Steps:
    """transfer end-test [template] list: move the items of the list one by one into an
    outbasket, which the template makes from ?in (the item) and ?out (the outbasket so
    far); stops at the end of the list or when the end test ([] for none) is true."""
    basket = sequence("transfer", inbasket)
    moved: Value = ()
    step = 1
    while basket:
        if limit != ():
            slots = (moved, basket)
            done = yield from run_template(runtime, "transfer", limit, slots, number=step)
            if truth(_output("transfer", limit, done), "transfer"):
                break
        slots = (moved, basket)
        result = yield from run_template(runtime, "transfer", template, slots, number=step)
        moved = _output("transfer", template, result)
        basket = basket[1:]
        step += 1
    return moved
