"""Named instrument presets, with where their numbers come from.

ZEUS: the straight endoscissors of the ZEUS Surgical Robot System
(Computer Motion, Inc.), as described in the paper's introduction:
stainless steel tube, 355 mm long, 3.35 mm outer and 1.47 mm inner
diameter; "a 1 N force applied to the tip of a cantilevered instrument
... causes a 15 mm tip deflection".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Young's modulus of AISI 304 stainless steel, Pa (handbook value: ASM
#: Handbook / MatWeb list 193-200 GPa; 193 GPa is the usual design value).
STAINLESS_304_YOUNGS_MODULUS_PA = 193e9


@dataclass(frozen=True)
class TubeInstrument:
    """A straight tubular shaft: length, diameters (m), Young's modulus (Pa)."""

    name: str
    length_m: float
    outer_diameter_m: float
    inner_diameter_m: float
    youngs_modulus_pa: float
    source: str

    @property
    def second_moment_m4(self) -> float:
        """I = pi (OD^4 - ID^4) / 64 of the tube cross-section, m^4."""
        return math.pi * (self.outer_diameter_m**4 - self.inner_diameter_m**4) / 64

    @property
    def ei_n_m2(self) -> float:
        """Bending stiffness E I, N m^2."""
        return self.youngs_modulus_pa * self.second_moment_m4


def cantilever_tip_deflection(force_n: float, length_m: float, ei_n_m2: float) -> float:
    """Small-deflection tip deflection of an end-loaded cantilever, F L^3 / (3 E I), m."""
    return force_n * length_m**3 / (3 * ei_n_m2)


def youngs_modulus_for_deflection(force_n: float, length_m: float, second_moment_m4: float,
                                  deflection_m: float) -> float:
    """The E (Pa) for which a cantilever deflects by ``deflection_m`` under ``force_n``."""
    return force_n * length_m**3 / (3 * second_moment_m4 * deflection_m)


ZEUS = TubeInstrument(
    name="zeus_endoscissors",
    length_m=0.355,
    outer_diameter_m=3.35e-3,
    inner_diameter_m=1.47e-3,
    youngs_modulus_pa=STAINLESS_304_YOUNGS_MODULUS_PA,
    source="paper, Sec. I: ZEUS straight endoscissors, stainless shaft 355 mm x OD 3.35 mm x "
           "ID 1.47 mm; E: AISI 304 handbook value",
)

#: The paper's cantilever claim: 1 N at the tip, about 15 mm deflection.
PAPER_CANTILEVER_FORCE_N = 1.0
PAPER_CANTILEVER_DEFLECTION_M = 0.015


def zeus_cantilever() -> dict:
    """The introduction's cantilever, computed: EI, deflection with handbook E, implied E."""
    deflection = cantilever_tip_deflection(PAPER_CANTILEVER_FORCE_N, ZEUS.length_m, ZEUS.ei_n_m2)
    implied_e = youngs_modulus_for_deflection(PAPER_CANTILEVER_FORCE_N, ZEUS.length_m,
                                              ZEUS.second_moment_m4, PAPER_CANTILEVER_DEFLECTION_M)
    return {
        "second_moment_m4": ZEUS.second_moment_m4,
        "ei_n_m2": ZEUS.ei_n_m2,
        "deflection_m": deflection,
        "youngs_modulus_pa": ZEUS.youngs_modulus_pa,
        "paper_deflection_m": PAPER_CANTILEVER_DEFLECTION_M,
        "implied_youngs_modulus_pa": implied_e,
        "implied_ei_n_m2": implied_e * ZEUS.second_moment_m4,
    }


PRESETS = {ZEUS.name: ZEUS}
