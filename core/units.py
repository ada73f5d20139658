"""Conversions between SI and the paper's US customary units.

The core computes in SI on plain floats and arrays; these functions are used at
the edges (CLI, app, files). All constants are exact by definition:

* 1 in = 0.0254 m (international yard and pound agreement, 1959)
* 1 lb (mass) = 0.45359237 kg (same agreement)
* g_n = 9.80665 m/s² (standard gravity, 3rd CGPM 1901)
* 1 lbf = 0.45359237 kg × g_n = 4.4482216152605 N

A weight density in lbf/in³ is converted to a mass density in kg/m³ by dividing
by g_n; since 1 lbf = 1 lb × g_n this is numerically the lb/in³ → kg/m³ factor.
"""

INCH = 0.0254  # m
SQUARE_INCH = INCH**2  # m²
CUBIC_INCH = INCH**3  # m³
POUND_MASS = 0.45359237  # kg
STANDARD_GRAVITY = 9.80665  # m/s²
POUND_FORCE = POUND_MASS * STANDARD_GRAVITY  # N, = 4.4482216152605
PSI = POUND_FORCE / SQUARE_INCH  # Pa, = 6894.757293168361
MILLIMETRE = 1e-3  # m
MEGAPASCAL = 1e6  # Pa
NEWTON_PER_CUBIC_MILLIMETRE = 1e9  # Pa/m: a bedding stiffness of 1 N/mm³ (= 1 MPa/mm)
KMH = 1000.0 / 3600.0  # m/s per km/h
MPH = 1609.344 / 3600.0  # m/s per mph (1 mi = 1609.344 m exactly)

#: Standard gravity in in/s², for Eq. 1 worked in the paper's units.
STANDARD_GRAVITY_IN = STANDARD_GRAVITY / INCH


def psi_to_pa(value):
    """Pressure [psi] → [Pa]."""
    return value * PSI


def pa_to_psi(value):
    """Pressure [Pa] → [psi]."""
    return value / PSI


def lbf_to_n(value):
    """Force [lbf] → [N]."""
    return value * POUND_FORCE


def n_to_lbf(value):
    """Force [N] → [lbf]."""
    return value / POUND_FORCE


def in_to_m(value):
    """Length [in] → [m]."""
    return value * INCH


def m_to_in(value):
    """Length [m] → [in]."""
    return value / INCH


def in2_to_m2(value):
    """Area [in²] → [m²]."""
    return value * SQUARE_INCH


def m2_to_in2(value):
    """Area [m²] → [in²]."""
    return value / SQUARE_INCH


def weight_density_to_mass_density(value):
    """Weight density [lbf/in³] → mass density [kg/m³] (divides by g_n)."""
    return value * POUND_FORCE / CUBIC_INCH / STANDARD_GRAVITY


def mass_density_to_weight_density(value):
    """Mass density [kg/m³] → weight density [lbf/in³] (multiplies by g_n)."""
    return value * STANDARD_GRAVITY * CUBIC_INCH / POUND_FORCE


def lb_in3_to_kg_m3(value):
    """Mass density [lb/in³] → [kg/m³]."""
    return value * POUND_MASS / CUBIC_INCH


def kg_m3_to_lb_in3(value):
    """Mass density [kg/m³] → [lb/in³]."""
    return value * CUBIC_INCH / POUND_MASS


class UnitSystem:
    """Labels and factors of one unit system, for converting at the edges.

    ``factor[q]`` is the size of the display unit of quantity ``q`` in SI, so
    ``si = display * factor`` (e.g. 1 psi = 6894.76 Pa).
    """

    def __init__(self, name, units):
        self.name = name
        self._units = dict(units)

    def __repr__(self):
        return f"UnitSystem({self.name!r})"

    def label(self, quantity):
        """Display label of ``quantity`` (e.g. ``"psi"``)."""
        return self._units[quantity][0]

    def factor(self, quantity):
        """SI size of one display unit of ``quantity``."""
        return self._units[quantity][1]

    def to_si(self, quantity, value):
        """Display value → SI value."""
        return value * self.factor(quantity)

    def from_si(self, quantity, value):
        """SI value → display value."""
        return value / self.factor(quantity)


SI = UnitSystem(
    "si",
    {
        "pressure": ("Pa", 1.0),
        "modulus": ("Pa", 1.0),
        "force": ("N", 1.0),
        "length": ("m", 1.0),
        "area": ("m²", 1.0),
        "mass_density": ("kg/m³", 1.0),
        "weight_density": ("N/m³", 1.0),
        "wave_speed": ("m/s", 1.0),
        "vehicle_speed": ("km/h", KMH),
        "small_length": ("mm", MILLIMETRE),
        "time": ("s", 1.0),
        "frequency": ("Hz", 1.0),
        "moment": ("N·m", 1.0),
    },
)

US = UnitSystem(
    "us",
    {
        "pressure": ("psi", PSI),
        "modulus": ("psi", PSI),
        "force": ("lbf", POUND_FORCE),
        "length": ("in", INCH),
        "area": ("in²", SQUARE_INCH),
        "mass_density": ("lb/in³", POUND_MASS / CUBIC_INCH),
        "weight_density": ("lbf/in³", POUND_FORCE / CUBIC_INCH),
        "wave_speed": ("in/s", INCH),
        "vehicle_speed": ("mph", MPH),
        "small_length": ("in", INCH),
        "time": ("s", 1.0),
        "frequency": ("Hz", 1.0),
        "moment": ("lbf·in", POUND_FORCE * INCH),
    },
)

UNIT_SYSTEMS = {"si": SI, "us": US}


def unit_system(name):
    """The :class:`UnitSystem` called ``name`` (``"si"`` or ``"us"``)."""
    from .errors import TreadexError

    try:
        return UNIT_SYSTEMS[str(name).lower()]
    except KeyError:
        raise TreadexError(f"units: expected 'si' or 'us', got {name!r}") from None


#: Display units of every quantity a design field or a figure is shown in: quantity → (SI unit of its values,
#: {system: (label, SI size of one display unit)}). The app, the CLI, reports and the JSON Schema all read it, so a
#: field says only its quantity. Designers read contact pressures in kPa, moduli in MPa and beddings in N/mm³ (not in
#: scientific notation); the belt's stiffnesses, tensions and masses have no customary US unit in tire practice and
#: are shown in SI in both systems.
DISPLAY = {
    "plain": ("", {"SI": ("", 1.0), "US": ("", 1.0)}),
    "small_length": ("m", {"SI": ("mm", MILLIMETRE), "US": ("in", INCH)}),
    "length": ("m", {"SI": ("m", 1.0), "US": ("in", INCH)}),
    "small_area": ("m^2", {"SI": ("mm²", MILLIMETRE**2), "US": ("in²", SQUARE_INCH)}),
    "area": ("m^2", {"SI": ("m²", 1.0), "US": ("in²", SQUARE_INCH)}),
    "resolution": ("1/m", {"SI": ("px/mm", 1 / MILLIMETRE), "US": ("px/in", 1 / INCH)}),
    "force": ("N", {"SI": ("N", 1.0), "US": ("lbf", POUND_FORCE)}),
    "pressure": ("Pa", {"SI": ("kPa", 1e3), "US": ("psi", PSI)}),
    "modulus": ("Pa", {"SI": ("MPa", MEGAPASCAL), "US": ("psi", PSI)}),
    "stiffness": ("Pa/m", {"SI": ("N/mm³", NEWTON_PER_CUBIC_MILLIMETRE), "US": ("psi/in", PSI / INCH)}),
    "mass_density": ("kg/m^3", {"SI": ("kg/m³", 1.0), "US": ("lb/in³", POUND_MASS / CUBIC_INCH)}),
    "weight_density": ("N/m^3", {"SI": ("N/m³", 1.0), "US": ("lbf/in³", POUND_FORCE / CUBIC_INCH)}),
    "wave_speed": ("m/s", {"SI": ("m/s", 1.0), "US": ("in/s", INCH)}),
    "vehicle_speed": ("m/s", {"SI": ("km/h", KMH), "US": ("mph", MPH)}),
    "time": ("s", {"SI": ("s", 1.0), "US": ("s", 1.0)}),
    "frequency": ("Hz", {"SI": ("Hz", 1.0), "US": ("Hz", 1.0)}),
    "angle": ("deg", {"SI": ("deg", 1.0), "US": ("deg", 1.0)}),
    "percent": ("%", {"SI": ("%", 1.0), "US": ("%", 1.0)}),
    "decibel": ("dB", {"SI": ("dB", 1.0), "US": ("dB", 1.0)}),
    "moment": ("N m", {"SI": ("N·m", 1.0), "US": ("lbf·in", POUND_FORCE * INCH)}),
    "bending": ("N m", {"SI": ("N·m", 1.0), "US": ("N·m", 1.0)}),
    "tension": ("N/m", {"SI": ("N/m", 1.0), "US": ("N/m", 1.0)}),
    "foundation": ("N/m^3", {"SI": ("N/m³", 1.0), "US": ("N/m³", 1.0)}),
    "areal_mass": ("kg/m^2", {"SI": ("kg/m²", 1.0), "US": ("kg/m²", 1.0)}),
}

#: The quantity a field of this SI unit is shown in when its declaration names none.
QUANTITY_OF_UNIT = {"": "plain", "m": "small_length", "m^2": "small_area", "1/m": "resolution", "N": "force",
                    "Pa": "modulus", "Pa/m": "stiffness", "kg/m^3": "mass_density", "m/s": "vehicle_speed",
                    "s": "time", "Hz": "frequency", "deg": "angle", "%": "percent", "dB": "decibel",
                    "N m": "bending", "N/m": "tension", "N/m^3": "foundation", "kg/m^2": "areal_mass"}


def display_unit(quantity, system="SI"):
    """``(label, SI size of one display unit)`` of ``quantity`` in ``system`` ("SI" or "US").

    Examples
    --------
    >>> display_unit("small_length", "US")
    ('in', 0.0254)
    >>> display_unit("modulus")
    ('MPa', 1000000.0)
    """
    from .errors import TreadexError

    if quantity not in DISPLAY:
        raise TreadexError(f"quantity: unknown {quantity!r}; valid: {', '.join(DISPLAY)}")
    systems = DISPLAY[quantity][1]
    key = str(system).upper()
    if key not in systems:
        raise TreadexError(f"units: expected 'SI' or 'US', got {system!r}")
    return systems[key]
