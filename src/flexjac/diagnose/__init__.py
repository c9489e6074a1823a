"""Where model and measured data disagree, and which missing effect explains it
(docs/diagnose.md): one session (:func:`diagnose`) or a fleet of them (``flexjac diagnose DIR``)."""

from flexjac.diagnose.candidates import CANDIDATES
from flexjac.diagnose.sanity import NotDiagnosable
from flexjac.diagnose.session import DiagnosisReport, diagnose, output_paths, run_demo_diagnosis

__all__ = ["CANDIDATES", "DiagnosisReport", "NotDiagnosable", "diagnose", "output_paths",
           "run_demo_diagnosis"]
