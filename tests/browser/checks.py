"""What a student does with each widget in the browser, and what must then be true.

Every check drives the widget through the page (key presses, mouse drags, clicks) and
raises ``AssertionError`` saying what a student would see go wrong.  "The value the kernel
received" is read from what the kernel writes back: the widget's read-out (``σ = 0.2``, set
by the Python callback), the run settings of the dashboard, the saved demonstration file,
and -- in the scratch notebooks -- a probe cell printing the widgets' ``.value``.

A check returns the values it last saw shown, by name, for :func:`check_kernel_values`.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from playwright.sync_api import Locator, expect

from rlfd_teach.demos import Demonstration
from rlfd_teach.domains.mario.env import ACTION_MEANINGS
from rlfd_teach.widgets.recorder import KEY_MOVES, MOVE_NAMES

from .lab import ACTION_TIMEOUT_MS, NotebookPage


def number(text: str) -> float:
    """The number a label shows: ``"0.2"``, ``"σ = 0.2"`` and ``"length = 128"`` -> 0.2, 0.2, 128.0."""
    return float(text.rsplit("=", 1)[-1].strip())


def shown_number(text: str) -> float | str:
    try:
        return number(text)
    except ValueError:
        return text


def fingerprint(outputs: list[Locator]) -> tuple[str, ...]:
    """What the outputs show: their text and the data of their images."""
    return tuple(output.evaluate("el => [...el.querySelectorAll('img')].map(i => i.src).join('|') + el.innerText")
                 for output in outputs)


def after(page: NotebookPage, action, changes: Locator, what: str) -> None:
    """Do ``action``, wait until the text of ``changes`` (written by the kernel) changes, then until it is idle."""
    before = changes.inner_text()
    action()
    try:
        expect(changes).not_to_have_text(before, timeout=ACTION_TIMEOUT_MS)
    except AssertionError:
        raise AssertionError(f"{what}: the kernel never answered (still {before!r})") from None
    page.wait_until_idle()


class Slider:
    """The ipywidgets slider with CSS class ``css_class`` inside ``container``.

    Its position is the handle's ``aria-valuenow``: the option's index for a
    SelectionSlider, the value for an IntSlider or FloatSlider.
    """

    def __init__(self, container: Locator, css_class: str):
        self.name = css_class
        self.element = container.locator(f".{css_class}")
        self.handle = self.element.locator(".noUi-handle")
        self.track = self.element.locator(".noUi-base")

    def shown(self) -> str:
        """The label next to the slider, as the student reads it."""
        return self.element.locator(".widget-readout").inner_text().strip()

    def position(self) -> float:
        return float(self.handle.get_attribute("aria-valuenow"))

    def bounds(self) -> tuple[float, float]:
        return float(self.handle.get_attribute("aria-valuemin")), float(self.handle.get_attribute("aria-valuemax"))

    def press(self, key: str) -> None:
        self.handle.focus()
        self.handle.press(key)

    def drag_to(self, position: float) -> None:
        """Drag the handle with the mouse to ``position`` (in :meth:`position` units) and let go."""
        low, high = self.bounds()
        track, handle = self.track.bounding_box(), self.handle.bounding_box()
        y = handle["y"] + handle["height"] / 2
        mouse = self.element.page.mouse
        mouse.move(handle["x"] + handle["width"] / 2, y)
        mouse.down()
        mouse.move(track["x"] + track["width"] * (position - low) / (high - low), y, steps=8)
        mouse.up()

    def farthest_position(self, *besides: float) -> float:
        """The whole-step position farthest from the handle, other than ``besides`` (and the handle's)."""
        low, high = self.bounds()
        here = self.position()
        candidates = [p for p in range(int(low), int(high) + 1) if p != here and p not in besides]
        return max(candidates, key=lambda position: abs(position - here))


def check_echoed_slider(page: NotebookPage, container: Locator, name: str, outputs: list[Locator]) -> str:
    """Slider ``rlfd-<name>-slider`` and the read-out ``rlfd-<name>-value`` its callback writes.

    As displayed, after a key press, after a drag and after dragging back to where the key
    left it, the number the slider shows must be the number the kernel received, and
    ``outputs`` must show something new for a new value and the same again for the same
    value.  The slider is left one key press from where it started (so a probe of the
    kernel's value afterwards is not the initial one).  Returns the label shown last.
    """
    slider, echo = Slider(container, f"rlfd-{name}-slider"), container.locator(f".rlfd-{name}-value")

    def shown_is_received(when: str) -> None:
        shown, received = slider.shown(), echo.inner_text().strip()
        assert number(shown) == number(received), (
            f"the {name} slider shows {shown} but the kernel received {received} ({when})")

    def moved(action, when: str) -> tuple[str, ...]:
        after(page, action, echo, f"{name} slider, {when}")
        shown_is_received(when)
        return fingerprint(outputs)

    shown_is_received("as first displayed")
    start, first = slider.position(), fingerprint(outputs)
    key = "ArrowRight" if start < slider.bounds()[1] else "ArrowLeft"
    keyed = moved(lambda: slider.press(key), f"after pressing {key}")
    keyed_position = slider.position()
    assert keyed_position != start and keyed != first, f"{key} on the {name} slider changed nothing shown"
    target = slider.farthest_position(start)
    dragged = moved(lambda: slider.drag_to(target), "after a drag")
    assert slider.position() == target, f"the {name} slider was dropped at {target} but sits at {slider.position()}"
    assert dragged != keyed, f"dragging the {name} slider to {slider.shown()} left the outputs unchanged"
    back = moved(lambda: slider.drag_to(keyed_position), "after dragging back")
    assert slider.position() == keyed_position, (
        f"the {name} slider was dragged back to {keyed_position} but sits at {slider.position()}")
    assert back == keyed, f"the {name} slider is back at {slider.shown()} but the outputs differ from before"
    return slider.shown()


def check_sigma_explorer(page: NotebookPage, explorer: Locator) -> dict[str, str]:
    """Both sliders of ``sigma_explorer()``, against the Φᴰ landscape and the learning curves."""
    outputs = [explorer.locator(".rlfd-landscape-output")]
    outputs += explorer.locator(".rlfd-curves-output").all()  # absent with learning_curve=False
    for output in outputs:
        expect(output.locator("img")).to_have_count(1)
    return {name: check_echoed_slider(page, explorer, name, outputs) for name in ("sigma", "length")}


def count_in(label: Locator) -> int:
    """The first whole number of a label: ``"steps recorded: 12"`` -> 12."""
    return int(re.search(r"\d+", label.inner_text()).group())


def check_demonstration_recorder(page: NotebookPage, recorder: Locator, notebook_dir: Path) -> dict[str, object]:
    """Play ``demonstration_recorder()``: buttons, keys, a new episode, save; check what was recorded.

    Every move must add one step, echo the move the kernel received and redraw the cart;
    "new episode" must start episode n + 1; the saved file must end with exactly the moves made.
    """
    steps, episode = recorder.locator(".rlfd-step-count"), recorder.locator(".rlfd-episode-count")
    last_move, cart = recorder.locator(".rlfd-last-move"), [recorder.locator(".rlfd-cart-output")]
    buttons = {0: recorder.locator(".rlfd-left-button"), 1: recorder.locator(".rlfd-right-button")}
    already, first_episode, moves = count_in(steps), count_in(episode), []

    def recorded(what: str) -> None:
        assert count_in(steps) == already + len(moves), (
            f"{what}: {already} + {len(moves)} moves made, the recorder shows {steps.inner_text()!r}")

    def click(action: int) -> None:
        drawn = fingerprint(cart)
        after(page, buttons[action].click, steps, f"the {MOVE_NAMES[action]} button")
        moves.append(action)
        recorded(f"the {MOVE_NAMES[action]} button")
        assert last_move.inner_text().endswith(f"({action})"), f"move {action} made, shown {last_move.inner_text()!r}"
        assert fingerprint(cart) != drawn, "the cart was not redrawn after a move"

    for action in (1, 1, 1, 0, 0):
        click(action)
    keys = recorder.locator(".rlfd-keys-input input")
    keys.click()
    for key in "dda":
        after(page, lambda: keys.press(key), steps, f"typing {key!r} into the key box")
        moves.append(KEY_MOVES[key])
        recorded(f"typing {key!r}")
    new_episode_starts = already + len(moves)
    after(page, recorder.locator(".rlfd-new-episode-button").click, episode, "the new-episode button")
    assert count_in(episode) == first_episode + 1, f"after 'new episode' the recorder shows {episode.inner_text()!r}"
    click(1)
    count, demo = saved_demonstration(page, recorder, notebook_dir)
    total = already + len(moves)
    assert count == len(demo) == total, f"{total} moves made, {len(demo)} saved"
    assert demo.actions.tolist()[already:] == moves, f"moves made {moves}, saved {demo.actions.tolist()[already:]}"
    assert demo.episode_starts.tolist()[-1] == new_episode_starts, f"episodes start at {demo.episode_starts}"
    return {"steps": total, "actions": demo.actions.tolist()}


def saved_demonstration(page: NotebookPage, widget: Locator, notebook_dir: Path) -> tuple[int, Demonstration]:
    """Press the widget's save button; (the number of steps it says it saved, the file loaded back)."""
    status = widget.locator(".rlfd-save-status")
    after(page, widget.locator(".rlfd-save-button").click, status, "the save button")
    saved = re.fullmatch(r"saved (\d+) steps to (.+)", status.inner_text().strip())
    assert saved, f"saving said {status.inner_text()!r}"
    return int(saved.group(1)), Demonstration.load(notebook_dir / saved.group(2))


def check_mario_player(page: NotebookPage, player: Locator, notebook_dir: Path) -> dict[str, object]:
    """Play ``mario_player()``: action buttons at one and at two ticks per press, then save.

    Every press must record the dropdown's number of ticks, echo the action the kernel received
    and redraw the screen; the saved file must end with exactly the actions played, tick by tick.
    """
    steps, last_move, screen = (player.locator(f".rlfd-{name}") for name in ("step-count", "last-move", "mario-screen"))
    already, played = count_in(steps), []

    def press(action: int, ticks: int) -> None:
        drawn = fingerprint([screen])
        after(page, player.locator(f".rlfd-mario-action-{action}").click, steps, f"the {ACTION_MEANINGS[action]} button")
        played.extend([action] * ticks)
        assert count_in(steps) == already + len(played), (
            f"{len(played)} ticks played, the player shows {steps.inner_text()!r}")
        assert last_move.inner_text().endswith(f"({action})"), f"action {action} pressed, shown {last_move.inner_text()!r}"
        assert fingerprint([screen]) != drawn, "the screen was not redrawn after a press"

    press(ACTION_MEANINGS.index("right"), 1)
    press(ACTION_MEANINGS.index("right+jump"), 1)
    player.locator(".rlfd-mario-ticks-per-press select").select_option(label="2")
    press(ACTION_MEANINGS.index("right+speed"), 2)
    count, demo = saved_demonstration(page, player, notebook_dir)
    total = already + len(played)
    assert count == len(demo) == total, f"{total} ticks played, {len(demo)} saved"
    assert demo.actions.tolist()[already:] == played, f"played {played}, saved {demo.actions.tolist()[already:]}"
    return {"steps": total, "actions": demo.actions.tolist()}


def check_learning_curve_dashboard(page: NotebookPage, dashboard: Locator) -> dict[str, object]:
    """Set ``learning_curve_dashboard()`` up with keys, a drag and clicks, press run, and read what ran.

    The run settings the kernel writes must name the ticked methods and the numbers the
    sliders show, and the learning curves must be drawn.
    """
    for method in ("rlfd-hat", "lfd"):  # fewer methods: a quicker run, and the ticks are checked
        dashboard.locator(f".rlfd-method-{method} input").uncheck()
    sliders = {name: Slider(dashboard, f"rlfd-{name}-slider") for name in ("length", "sigma", "trials", "episodes")}
    sliders["length"].press("ArrowLeft")
    sliders["sigma"].drag_to(sliders["sigma"].farthest_position())
    sliders["trials"].press("Home")
    sliders["episodes"].press("Home")
    shown = {name: slider.shown() for name, slider in sliders.items()}
    boxes = dashboard.locator(".widget-checkbox")
    ticked = [box.inner_text().strip() for box in boxes.all() if box.locator("input").is_checked()]
    curves = [dashboard.locator(".rlfd-curves-output")]
    after(page, dashboard.locator(".rlfd-run-button").click, dashboard.locator(".rlfd-run-settings"), "run")
    expect(dashboard.locator(".rlfd-status")).to_contain_text("done", timeout=ACTION_TIMEOUT_MS)
    page.wait_until_idle()
    settings = dashboard.locator(".rlfd-run-settings").inner_text()
    ran = re.fullmatch(r"ran: (?P<methods>[^;]+); .+, length = (?P<length>[^;]+); σ = (?P<sigma>[^;]+); "
                       r"(?P<trials>\d+) trials × (?P<episodes>\d+) episodes", settings.strip())
    assert ran, f"the run settings read {settings!r}"
    assert ran["methods"] == ", ".join(ticked), f"ticked {ticked}, ran {ran['methods']}"
    received = {name: ran[name] for name in sliders}
    assert {name: number(value) for name, value in received.items()} == {
        name: number(value) for name, value in shown.items()}, f"sliders show {shown}, the kernel ran {received}"
    expect(curves[0].locator("img")).to_have_count(1)
    return {**shown, "methods": ticked}


def check_kernel_values(page: NotebookPage, probe_cell: int, shown: dict[str, object]) -> None:
    """Run the probe cell through the UI; the values it prints must be the values ``shown``."""
    printed = json.loads(page.run_cell(probe_cell).strip().splitlines()[-1])
    held = {name: printed[name] for name in shown}
    expected = {name: shown_number(value) if isinstance(value, str) else value for name, value in shown.items()}
    assert held == expected, f"the page shows {shown}, the kernel holds {held}"
