"""The warning filters under threads: one block at a time, and simulate(warn=False) leaves them alone."""

import threading
import time
import warnings

from core._warnings import captured
from core.cache import ResultCache
from core.design import Design
from core.simulation import simulate


def test_a_second_thread_waits_until_the_first_has_put_the_filters_back():
    before = list(warnings.filters)
    inside, seen = threading.Event(), {}

    def first():
        with captured():
            warnings.simplefilter("error")
            inside.set()
            time.sleep(0.2)  # the second thread tries to change the filters meanwhile
            seen["first"] = warnings.filters[0][0]

    def second():
        inside.wait()
        with captured():
            warnings.simplefilter("ignore")
            seen["second"] = warnings.filters[0][0]
            time.sleep(0.4)  # still inside when the first looks

    threads = [threading.Thread(target=first), threading.Thread(target=second)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert seen == {"first": "error", "second": "ignore"}  # without the lock the first sees "ignore"
    assert warnings.filters == before


def test_a_quiet_run_keeps_its_warnings_as_notes_and_gives_none():
    design = Design().replace({"road.kind": "smooth", "tread.element_size": 2e-3,
                               "analysis.upper_frequency": 2500.0})  # set above C/(4h): it warns
    with warnings.catch_warnings(record=True) as given:
        warnings.simplefilter("always")
        quiet = simulate(design, cache=ResultCache(), warn=False)
    assert given == [] and any("quasi-static" in note for note in quiet.notes)
    with warnings.catch_warnings(record=True) as given:
        warnings.simplefilter("always")
        loud = simulate(design, cache=ResultCache())
    assert sorted(str(w.message).splitlines()[0] for w in given) == list(loud.notes) == list(quiet.notes)

