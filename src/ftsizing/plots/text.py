"""Labels the installed fonts can draw: CJK, emoji and other scripts in effector names.

Matplotlib draws with one font family list. A character that none of them has is drawn
as an empty box, and matplotlib warns about it in several lines with source paths, once
per figure. Here instead:

* while a figure is saved (:func:`savefig`), the sans-serif list starts with DejaVu Sans
  and goes on with the installed fonts known to cover other scripts (Noto CJK,
  WenQuanYi, Droid Sans Fallback, Noto Emoji, Symbola), so that matplotlib's
  per-character fallback draws what they hold;
* a character that no installed font has is replaced by ``?`` before drawing, and one
  :class:`GlyphWarning` per run names the characters (``ftsizing: warning: ...``).
"""

from __future__ import annotations

import functools
import warnings

import matplotlib
from matplotlib import font_manager
from matplotlib.text import Text
from matplotlib.ticker import Formatter

__all__ = ["FALLBACK_FAMILIES", "GlyphWarning", "drawable", "fallback_fonts", "make_drawable", "savefig"]

#: Families tried after DejaVu Sans, in order, when installed (colour-bitmap emoji fonts
#: are left out: the Agg renderer cannot draw them).
FALLBACK_FAMILIES = (
    "DejaVu Sans",
    "Noto Sans CJK JP",
    "Noto Sans CJK SC",
    "Noto Sans CJK TC",
    "Noto Sans CJK KR",
    "Source Han Sans",
    "WenQuanYi Zen Hei",
    "WenQuanYi Micro Hei",
    "Droid Sans Fallback",
    "Noto Sans",
    "Noto Emoji",
    "Symbola",
)

#: What a character no installed font has is drawn as.
REPLACEMENT = "?"

#: Characters already warned about in this process (forked figure processes inherit it).
_WARNED: set[str] = set()


class GlyphWarning(UserWarning):
    """A label holds characters that no installed font can draw; they are drawn as ``?``."""


@functools.cache
def _installed() -> tuple[tuple[str, str], ...]:
    """(family, font file) of each installed family of :data:`FALLBACK_FAMILIES`."""
    files = {}
    for entry in font_manager.fontManager.ttflist:
        if entry.name in FALLBACK_FAMILIES and entry.style == "normal":
            files.setdefault(entry.name, entry.fname)
    return tuple((f, files[f]) for f in FALLBACK_FAMILIES if f in files)


@functools.cache
def _coverage() -> frozenset[int]:
    """Code points that some installed fallback family draws."""
    from matplotlib.ft2font import FT2Font

    points: set[int] = set()
    for _, path in _installed():
        try:
            points |= set(FT2Font(path).get_charmap())
        except (OSError, RuntimeError, ValueError):  # an unreadable font file: skip it
            continue
    return frozenset(points)


def fallback_fonts() -> dict:
    """rc settings: sans-serif text in DejaVu Sans, then each installed family that covers more."""
    families = [f for f, _ in _installed()]
    rest = [f for f in matplotlib.rcParams["font.sans-serif"] if f not in families]
    return {"font.sans-serif": families + rest}


def savefig(fig, path, **options) -> None:
    """``fig.savefig(path, **options)`` with every label drawable (:func:`make_drawable`).

    The fallback fonts apply while the figure is drawn only: the user's matplotlib
    settings are left as they are.
    """
    make_drawable(fig)
    with matplotlib.rc_context(fallback_fonts()):
        fig.savefig(path, **options)


def drawable(text: str) -> tuple[str, set[str]]:
    """``text`` with every character no installed font has replaced; and those characters.

    Whitespace and control characters are left alone (they draw no glyph).
    """
    covered = _coverage()
    if not covered:  # no font found at all: leave the text to matplotlib
        return text, set()
    missing = {c for c in text if not c.isspace() and ord(c) >= 32 and ord(c) not in covered}
    if not missing:
        return text, set()
    return "".join(REPLACEMENT if c in missing else c for c in text), missing


def make_drawable(fig) -> set[str]:
    """Replace the characters no installed font has in every text of ``fig``; warn once.

    Returns the characters replaced. One :class:`GlyphWarning` names the characters not
    warned about before in this process.
    """
    missing: set[str] = set()
    for artist in fig.findobj(Text):
        text, lost = drawable(artist.get_text())
        if lost:
            artist.set_text(text)
            missing |= lost
    for ax in fig.axes:  # tick labels are made at draw time, by the axes' formatters
        for axis in (ax.xaxis, ax.yaxis, getattr(ax, "zaxis", None)):
            if axis is not None:
                missing |= _drawable_ticks(axis)
    warn_missing(missing)
    return missing


def _drawable_ticks(axis) -> set[str]:
    """Wrap ``axis``'s formatters whose labels hold undrawable characters; those characters."""
    missing: set[str] = set()
    for locs, get, put in (
        (axis.get_majorticklocs(), axis.get_major_formatter, axis.set_major_formatter),
        (axis.get_minorticklocs(), axis.get_minor_formatter, axis.set_minor_formatter),
    ):
        formatter = get()
        formatter.set_locs(locs)
        lost = set().union(*(drawable(str(t))[1] for t in formatter.format_ticks(locs)))
        if lost:
            put(_DrawableFormatter(formatter))
            missing |= lost
    return missing


class _DrawableFormatter(Formatter):
    """Another formatter's tick labels, with the characters no installed font has replaced."""

    def __init__(self, inner):
        self.inner = inner

    def __call__(self, x, pos=None):
        return drawable(str(self.inner(x, pos)))[0]

    def format_ticks(self, values):
        return [drawable(str(t))[0] for t in self.inner.format_ticks(values)]

    def set_locs(self, locs):
        self.inner.set_locs(locs)

    def get_offset(self):
        return self.inner.get_offset()

    def set_axis(self, axis):
        super().set_axis(axis)
        self.inner.set_axis(axis)


def warn_missing(missing: set[str]) -> None:
    """One warning for the characters of ``missing`` not warned about yet."""
    new = sorted(missing - _WARNED)
    if not new:
        return
    _WARNED.update(new)
    shown = " ".join(f"{c!r} (U+{ord(c):04X})" for c in new[:8]) + (" ..." if len(new) > 8 else "")
    warnings.warn(
        f"no installed font draws {shown}: drawn as {REPLACEMENT!r} in the figures "
        "(install a font with these characters, e.g. Noto Sans CJK, to draw them)",
        GlyphWarning,
        stacklevel=2,
    )
