"""The public API documents what it takes and what it gives (numpydoc).

Every name in ``ftsizing.__all__`` is walked: functions, and the public methods a public
class defines. A docstring fails when a parameter of the signature is not in its
Parameters section, when Parameters names an argument the signature does not have, or
when a function that returns a value has no Returns (or Yields) section. A function
taking ``**kwargs`` may document it as ``**kwargs`` or by the keywords it accepts. The sections
are read by the small parser below (numpydoc's headings: a title underlined by dashes).
"""

import ast
import inspect
import re
import textwrap

import pytest

import ftsizing

#: A numpydoc section heading: a title line, then a line of dashes as long.
_HEADING = re.compile(r"^(?P<title>[A-Z][A-Za-z ]*)\n(?P<rule>-{3,})$", re.MULTILINE)
#: An entry line of a Parameters section: ``name : type``, ``a, b : type`` or ``name``.
_ENTRY = re.compile(r"^(?P<names>\*{0,2}[A-Za-z_][\w]*(?:\s*,\s*\*{0,2}[A-Za-z_][\w]*)*)\s*(?::.*)?$")


def sections(doc: str | None) -> dict[str, str]:
    """The numpydoc sections of a docstring: title -> its body (dedented), in order.

    Parameters
    ----------
    doc : str or None
        The raw docstring (as ``obj.__doc__``).

    Returns
    -------
    dict of str to str
        Empty when the docstring has no section headings.
    """
    text = inspect.cleandoc(doc or "")
    heads = list(_HEADING.finditer(text))
    out = {}
    for head, nxt in zip(heads, [*heads[1:], None]):
        end = nxt.start() if nxt is not None else len(text)
        out[head["title"].strip()] = textwrap.dedent(text[head.end() : end]).strip("\n")
    return out


def documented_parameters(doc: str | None) -> list[str]:
    """The names a docstring's Parameters section documents (``*args`` as ``args``).

    Parameters
    ----------
    doc : str or None
        The raw docstring.

    Returns
    -------
    list of str
        Entry names at the section's own indentation, in order; descriptions (indented
        further) are skipped.
    """
    body = sections(doc).get("Parameters", "")
    names = []
    for line in body.splitlines():
        if not line.strip() or line[0].isspace():
            continue
        match = _ENTRY.match(line.strip())
        if match:
            names += [n.strip().lstrip("*") for n in match["names"].split(",")]
    return names


def signature_parameters(func) -> list[str]:
    """The parameters a caller passes: the signature without ``self`` and ``cls``.

    Parameters
    ----------
    func : callable
        A function or an unbound method.

    Returns
    -------
    list of str
    """
    params = inspect.signature(func).parameters
    return [name for name in params if name not in ("self", "cls")]


def returns_value(func) -> bool:
    """Whether ``func``'s own body has a ``return <value>`` (``return None`` does not count).

    Parameters
    ----------
    func : callable
        A Python function (its source is parsed).

    Returns
    -------
    bool
        Also True when the return annotation is neither absent nor None.
    """
    annotation = inspect.signature(func).return_annotation
    if annotation not in (inspect.Signature.empty, None, "None"):
        return True
    tree = ast.parse(textwrap.dedent(inspect.getsource(func)))
    body = tree.body[0]
    stack = list(body.body)
    while stack:
        node = stack.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            continue  # a nested definition's returns are its own
        if isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                return True
        if isinstance(node, ast.Yield | ast.YieldFrom):
            return True
        stack.extend(ast.iter_child_nodes(node))
    return False


def problems(func) -> list[str]:
    """What is wrong with one function's docstring; empty when nothing is.

    Parameters
    ----------
    func : callable
        A function or an unbound method.

    Returns
    -------
    list of str
        One message per problem: an undocumented parameter, a documented one the
        signature does not have, a value returned without a Returns section.
    """
    documented = documented_parameters(func.__doc__)
    actual = signature_parameters(func)
    extra = [p for p in documented if p not in actual]
    var_keyword = [
        p.name for p in inspect.signature(func).parameters.values() if p.kind is inspect.Parameter.VAR_KEYWORD
    ]
    if var_keyword and extra:
        # ``**kwargs`` documented by the keywords it takes; those names are not in the signature
        documented, extra = [*documented, *var_keyword], []
    found = [f"parameter {p!r} is not documented" for p in actual if p not in documented]
    found += [f"documents {p!r}, which the signature does not have" for p in extra]
    heads = sections(func.__doc__)
    if returns_value(func) and not ({"Returns", "Yields"} & heads.keys()):
        found.append("returns a value but has no Returns section")
    return found


def _public_functions():
    """(qualified name, function) of every public function and public method of a public class."""
    out = []
    for name in ftsizing.__all__:
        obj = getattr(ftsizing, name)
        if inspect.isclass(obj):
            for attr, value in vars(obj).items():
                if attr.startswith("_"):
                    continue
                if isinstance(value, staticmethod | classmethod):
                    value = value.__func__
                if inspect.isfunction(value):
                    out.append((f"{name}.{attr}", value))
        elif inspect.isfunction(obj):
            out.append((name, obj))
    return out


PUBLIC = _public_functions()


def test_the_walk_covers_the_api():
    """Every public function is walked, and the classes' methods with them."""
    names = {n for n, _ in PUBLIC}
    assert {"xacai", "assess", "size_case", "load_scenario", "Vehicle.without", "FailureCase.parse"} <= names
    assert len(PUBLIC) > 40


@pytest.mark.parametrize(("name", "func"), PUBLIC, ids=[n for n, _ in PUBLIC])
def test_public_docstring(name, func):
    assert problems(func) == [], f"{name}: " + "; ".join(problems(func))


# The checker against planted violations: each function below breaks one rule.


def _undocumented(a, b):
    """Sum.

    Parameters
    ----------
    a : float
    """
    del a, b


def _stale(a):
    """Nothing.

    Parameters
    ----------
    a : float
    gone : int
        Removed from the signature.
    """
    del a


def _no_returns(a):
    """Twice ``a``.

    Parameters
    ----------
    a : float
    """
    return 2 * a


def _complete(a, *, shape=(3,), **options):
    """A docstring the checker accepts.

    Parameters
    ----------
    a, shape : float, tuple
        Two entries on one line.
    **options
        Anything else.

    Returns
    -------
    float
    """

    def inner():
        return 1  # a nested function's return is not this function's

    del inner, options
    return a


def _keywords(a, **kwargs):
    """Keywords documented by name.

    Parameters
    ----------
    a : float
    seed : int
        Taken from ``kwargs``.
    """
    del a, kwargs


def _keywords_undocumented(a, **kwargs):
    """``kwargs`` left out.

    Parameters
    ----------
    a : float
    """
    del a, kwargs


def _returns_none(a):
    """Nothing returned.

    Parameters
    ----------
    a : object
    """
    if a:
        return None
    return


@pytest.mark.parametrize(
    ("func", "expected"),
    [
        (_undocumented, ["parameter 'b' is not documented"]),
        (_stale, ["documents 'gone', which the signature does not have"]),
        (_no_returns, ["returns a value but has no Returns section"]),
        (_complete, []),
        (_keywords, []),
        (_keywords_undocumented, ["parameter 'kwargs' is not documented"]),
        (_returns_none, []),
    ],
)
def test_the_checker_catches_planted_violations(func, expected):
    assert problems(func) == expected


def test_sections_parse_numpydoc_headings():
    doc = """Summary.

    Parameters
    ----------
    x : (n,) ndarray
        Described
        on two lines.
    y : int

    Returns
    -------
    float
    """
    assert list(sections(doc)) == ["Parameters", "Returns"]
    assert documented_parameters(doc) == ["x", "y"]
    assert documented_parameters("No sections at all.") == []


# References and Examples: every public function and class cites its source and shows its use.

import doctest  # noqa: E402


def _public_objects():
    """(name, object) of every function and class in ``ftsizing.__all__`` (data such as INDICES left out)."""
    out = []
    for name in ftsizing.__all__:
        obj = getattr(ftsizing, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            out.append((name, obj))
    return out


OBJECTS = _public_objects()


def missing_sections(obj) -> list[str]:
    """The numpydoc sections a public function or class lacks.

    A function needs Parameters (when it takes any), Returns (when it returns a value),
    References (the paper and the equation) and Examples; a class needs Parameters or
    Attributes (what it is made of; not an exception that only names a kind of error),
    References and Examples. Examples must hold a doctest.

    Parameters
    ----------
    obj : function or class

    Returns
    -------
    list of str
        The missing section titles, in numpydoc order; ``"Examples (no >>> line)"`` when the
        section is there without a doctest.
    """
    heads = sections(obj.__doc__)
    missing = []
    if inspect.isclass(obj):
        exception_alone = issubclass(obj, BaseException) and "__init__" not in vars(obj)
        if not exception_alone and not {"Parameters", "Attributes"} & heads.keys():
            missing.append("Parameters or Attributes")
    else:
        if signature_parameters(obj) and "Parameters" not in heads:
            missing.append("Parameters")
        if returns_value(obj) and not {"Returns", "Yields"} & heads.keys():
            missing.append("Returns")
    missing += [title for title in ("References", "Examples") if title not in heads]
    if "Examples" in heads and ">>>" not in heads["Examples"]:
        missing.append("Examples (no >>> line)")
    return missing


@pytest.mark.parametrize(("name", "obj"), OBJECTS, ids=[n for n, _ in OBJECTS])
def test_public_object_cites_its_source_and_shows_its_use(name, obj):
    assert missing_sections(obj) == [], f"{name}: missing {', '.join(missing_sections(obj))}"


def _example_free(a):
    """Twice ``a``.

    Parameters
    ----------
    a : float

    Returns
    -------
    float

    References
    ----------
    The sizing paper, eq 1.
    """
    return 2 * a


class _Unsourced:
    """A class with its attributes and an example, but no reference.

    Attributes
    ----------
    x : float

    Examples
    --------
    >>> _Unsourced().x
    1.0
    """

    x = 1.0


def _prose_example(a):
    """Twice ``a``.

    Parameters
    ----------
    a : float

    Returns
    -------
    float

    References
    ----------
    The sizing paper, eq 1.

    Examples
    --------
    Call it with a number.
    """
    return 2 * a


@pytest.mark.parametrize(
    ("obj", "expected"),
    [
        (_example_free, ["Examples"]),
        (_Unsourced, ["References"]),
        (_prose_example, ["Examples (no >>> line)"]),
        (_undocumented, ["References", "Examples"]),
    ],
)
def test_the_section_check_catches_planted_gaps(obj, expected):
    assert missing_sections(obj) == expected


#: Two of the flags of ``doctest_optionflags`` (pyproject.toml; NUMBER is pytest's own).
FLAGS = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS


def run_examples(obj, name: str) -> doctest.TestResults:
    """Run the doctest of one object's own docstring (not its methods'), in a fresh namespace.

    Parameters
    ----------
    obj : function or class
    name : str
        The name reported.

    Returns
    -------
    doctest.TestResults
        ``(failed, attempted)``.
    """
    test = doctest.DocTestParser().get_doctest(obj.__doc__ or "", {"fts": ftsizing}, name, None, 0)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    runner.run(test, out=_collect.append)
    return runner.summarize(verbose=False)


_collect: list[str] = []


@pytest.mark.parametrize(("name", "obj"), OBJECTS, ids=[n for n, _ in OBJECTS])
def test_public_examples_run(name, obj):
    """Each public object's Examples run and give what they show (``fts`` is ``ftsizing``)."""
    _collect.clear()
    failed, attempted = run_examples(obj, name)
    assert attempted > 0, f"{name}: no doctest"
    assert failed == 0, "".join(_collect)


def test_the_example_runner_catches_a_wrong_output():
    def wrong():
        """Examples
        --------
        >>> 1 + 1
        3
        """

    def right():
        """Examples
        --------
        >>> B, zero = [[1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [0.0, 0.0]]
        >>> round(fts.xacai(B, zero, [-1, -1], [1, 1], [0.5, 0]).value, 3)
        0.5
        """

    assert run_examples(wrong, "wrong").failed == 1
    assert run_examples(right, "right") == (0, 2)
