"""The Spectra tab's audio player in real headless chromium: made on request, its source decodes to the design's signal.

The served app opens with ``Design()``; the player renders it with its defaults (the
leading zone, 5 s at 44.1 kHz, peak at -1 dBFS). The test reads the audio element's
data URL from the page, decodes it, and compares it with the signal it computes here
through :func:`core.sound.listen` (the two share the design, not the code path that
made the page's file).
"""

import base64

import numpy as np
import pytest
from playwright.sync_api import expect

from core.design import Design
from core.sound import ListeningRequest, listen, read_wav

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)

SOURCE_JS = """() => {
  const found = [];
  function walk(root) {
    for (const el of root.querySelectorAll('*')) {
      if (el.tagName === 'AUDIO') found.push(el.src);
      if (el.shadowRoot) walk(el.shadowRoot);
    }
  }
  walk(document);
  return found.filter(src => src.startsWith('data:audio/') && src.split(',')[1].length > 0);
}"""


def test_the_spectra_tabs_player_loads_the_designs_sound(app):
    page = app.page
    app.tab("Spectra")
    button = page.locator(".w-listen-spectra-button button")
    expect(button).to_be_visible(timeout=60_000)
    assert page.evaluate(SOURCE_JS) == []  # nothing rendered before the button is pressed (empty sources)
    button.click()
    expect(page.locator(".w-listen-spectra-status").get_by_text("pitch tone", exact=False)).to_be_visible(
        timeout=120_000)
    page.wait_for_function(f"({SOURCE_JS})().length > 0", timeout=30_000)
    source = page.evaluate(SOURCE_JS)[0]
    header, data = source.split(",", 1)
    assert header == "data:audio/wav;base64"
    wav = read_wav(base64.b64decode(data))
    expected = listen(Design(), ListeningRequest(source="leading", seconds=5.0, rate=44100)).samples
    assert wav.rate == 44100 and wav.samples.size == expected.size
    assert np.max(np.abs(wav.signal - expected)) <= 0.5 * wav.gain / 32767 * (1 + 1e-9)
    ready = page.evaluate("""() => new Promise(resolve => {
      function find(root) {
        for (const el of root.querySelectorAll('*')) {
          if (el.tagName === 'AUDIO' && el.src.split(',')[1]) return el;
          if (el.shadowRoot) { const inner = find(el.shadowRoot); if (inner) return inner; }
        }
        return null;
      }
      const audio = find(document);
      if (audio.readyState >= 1) return resolve({state: audio.readyState, duration: audio.duration});
      audio.addEventListener('loadedmetadata', () => resolve({state: audio.readyState, duration: audio.duration}));
      audio.addEventListener('error', () => resolve({state: -1, duration: null}));
      audio.load();
    })""")
    assert ready["state"] >= 1 and ready["duration"] == pytest.approx(5.0, abs=0.01)  # chromium decoded it
    assert app.attr("error") == "" and "Traceback" not in page.content()
    assert app.console_errors == [] and app.outside_requests == []
