"""Round-off: a relative error below :data:`ROUND_OFF` is shown as the bound, never as its digits.

An equilibrium error of 3.41e-16 on one machine is 5.68e-16 on another (the CPU and
the BLAS decide); what a designer can rely on, and a test can check on any machine,
is that it lies below the bound.
"""

#: A relative error below this is round-off; its digits depend on the CPU and the BLAS, so the text shows the bound.
ROUND_OFF = 1e-12


def relative_error_text(value, bound=ROUND_OFF):
    """A relative error as text: ``"< 1e-12"`` when it is round-off, else its digits.

    >>> relative_error_text(3.4e-16), relative_error_text(2.5e-9)
    ('< 1e-12', '2.50e-09')
    """
    return f"< {bound:g}" if value < bound else f"{value:.2e}"


def relative_error_relation(value, bound=ROUND_OFF):
    """The relation a sentence states: ``"< 1e-12"`` for round-off, ``"= 2.50e-09"`` otherwise.

    >>> f"|ΣP·A − F|/F {relative_error_relation(5.7e-16)}"
    '|ΣP·A − F|/F < 1e-12'
    """
    text = relative_error_text(value, bound)
    return text if text.startswith("<") else f"= {text}"
