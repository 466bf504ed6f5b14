"""Parse, validate, sandbox and run behaviour programs; budgets and the safety layer."""

from genem.execution.errors import ParameterRejected, ProgramError, ProgramRejected, RunStopped
from genem.execution.runner import RunResult, run_program
from genem.execution.safety import SafetyLayer
from genem.execution.sandbox import Limits
from genem.execution.validator import Program, validate

__all__ = ["Limits", "ParameterRejected", "Program", "ProgramError", "ProgramRejected", "RunResult", "RunStopped", "SafetyLayer",
           "run_program", "validate"]
