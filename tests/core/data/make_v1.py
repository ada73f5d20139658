"""Write version-1 project files with the app of commit 20be435, and the histories its runs gave."""
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np

# The app of commit 20be435 that runs this script has these modules; this tree has no core.project
# or dashboard.project_io, so ruff would sort them as third-party.
# isort: off
from core.project import project_to_json
from dashboard.project_io import project_of_state
from dashboard.state import AppState
# isort: on

out = Path(sys.argv[1])

def save(state, name):
    (out / f"{name}.treadex.json").write_text(project_to_json(project_of_state(state)))
    r = state.run.result
    np.savez(out / f"{name}.histories.npz", p_avg=r.p_avg, time=r.time,
             **{f"zone_{k}": v for k, v in r.zone_force.items()}, probe_force=r.probe_force)
    print(name, state.last_error or "ok", r.p_avg.shape, state.run.kinematics.steps)

# 1. the app's opening design, as its Save project button wrote it
state = AppState()
(out / "v1-default.treadex.json").write_text(project_to_json(project_of_state(state)))
print("default", state.run.kinematics.steps)

# 2. a library pattern on a sine road, with a probe, load, speed and compound changed
state = AppState(compute=False)
state.tread.pattern = "block-tiebar"  # outside a hold: the app loads the pattern's image and metadata
with state.hold():
    state.tread.element_size = 2.0
    state.road.kind = "sine"
    state.road.wavelength = 12.0
    state.road.amplitude = 0.4
    state.road.direction = 30.0
    state.operating.load = 4500.0
    state.operating.speed = 60.0
    state.operating.revolutions = 0.5
    state.operating.modulus = 4.0
    state.operating.probes = [[10, 20]]
save(state, "v1-sine")

# 3. an uploaded image with an annotation, a measured footprint (CSV) and a road file (.npy), US units
image = np.full((120, 160), 255, np.uint8)
image[:, 40:48] = 0          # a circumferential groove
image[20:28, 90:150] = 0     # a lateral slot
buf = __import__("io").BytesIO()
iio.imwrite(buf, image, extension=".png")
state = AppState(compute=False)
state.upload_tread_image("scan.png", buf.getvalue())
with state.hold():
    state.tread.width = 160.0
    state.tread.length = 120.0
    state.tread.element_size = 2.0
    state.tread.band = "circumference"
    state.tread.circumference = 1200.0
    state.footprint.width = 120.0
    state.footprint.length = 100.0
region = next(r for r in state.tread_result.regions.regions if r.area_m2 < 1e-3)
state.set_region_ratio(region.id, 0.3)
grid = np.outer(np.hanning(40) + 0.1, np.hanning(30) + 0.1)
csv = "\n".join(",".join(f"{v:.6f}" for v in row) for row in grid).encode()
state.upload_footprint_map("film.csv", csv)
rng = np.random.default_rng(3)
heights = rng.normal(0, 0.3, (340, 34)).astype(np.float32)
npy = __import__("io").BytesIO()
np.save(npy, heights)
state.road.file_spacing = 4.0
state.upload_road_file("chip.npy", npy.getvalue())
state.operating.units = "US"
save(state, "v1-upload")
