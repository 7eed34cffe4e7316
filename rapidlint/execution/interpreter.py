"""The RAPID interpreter of the execution tier: runs a task in a cell and records a :class:`Trace`.

Semantics, as the controller runs a program (RAPID kernel / overview manuals, RW6):

* Data: module data of every module of the task (LOCAL data per module), initialised on first use from its
  declaration (so a CONST may use another declared later or in another module), routine data on every call;
  built-in data (``v100``, ``z10``, ``fine``, ``tool0`` …) from the catalog; cell signals are predefined data.
* Calls: IN parameters are copies; VAR, INOUT and PERS parameters refer to the caller's data (array elements and
  record components too); optional parameters, switches, ``\\Name?Par`` and ``Present``. A FUNC that ends without
  RETURN raises ERR_FNCNORET. Late binding ``%"name"%`` calls a PROC by name (ERR_REFUNKPRC when there is none).
* Statements: IF / compact IF, FOR (step 1, or −1 when the start is above the end, when STEP is omitted; it runs
  while the counter lies between the start and end values), WHILE,
  TEST, GOTO to a label of the same or an enclosing statement list, RETURN, EXIT, RAISE. ``AND``/``OR`` are
  evaluated left to right and stop early (so a guarded array access does not fail).
* Errors: an error raised by a statement (division by zero ERR_DIVZERO, index ERR_OUTOFBND, a wait's ERR_WAIT_MAXTIME,
  ``RAISE`` …) goes to the ERROR handler of the routine (all errors, or the listed ones); RETRY runs the failing
  statement again, TRYNEXT continues after it, RETURN leaves the routine, RAISE passes the error to the caller,
  whose handler sees it at the call statement. An error no handler takes, an error raised inside a handler, and a
  handler that reaches its end without any of these go to the system error handler, which stops the task
  (termination ``runtime-error``) — RAPID reference manual, Basic characteristics, "Error recovery".
* Motion, I/O and parts: :mod:`rapidlint.execution.moves` and :mod:`rapidlint.execution.cellstate`.
* Budgets: at most ``step_budget`` statements, ``time_budget_s`` seconds of simulated time and ``max_depth`` nested
  calls; running out ends the run with a termination reason, never a hang. A wait that can never end in this
  cell (nothing pending can change what it waits for) ends the run as ``blocked``.
* One cycle of ``main`` is run (the controller's single-cycle mode). Interrupts (CONNECT, ISignalDI, ITimer) and
  TRAPs, other tasks, and operator input are not simulated; an instruction that is not simulated is skipped with
  one note per instruction name, and file, socket and serial instructions are no-ops with one note each.

Nothing of the program is ever evaluated as Python: every construct goes through this interpreter.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rapidlint import call_budget
from rapidlint.errors import RapidlintError
from rapidlint.execution import builtins as builtin_functions
from rapidlint.execution.arguments import BoundArgs
from rapidlint.execution.cellstate import CellState
from rapidlint.execution.errors import (
    Blocked,
    BudgetExceeded,
    ExitSignal,
    GotoSignal,
    RapidError,
    RetrySignal,
    ReturnSignal,
    TryNextSignal,
    Unsupported,
)
from rapidlint.execution.trace import Note, RapidRuntimeError, SourceRef, Termination, Trace
from rapidlint.execution.values import (
    Array,
    CompSlot,
    ElemSlot,
    Opaque,
    Record,
    Signal,
    TypeSystem,
    ValueSlot,
    Var,
    copy_value,
    pos_of,
    quat_of,
)
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile, TaskContext

DEFAULT_STEP_BUDGET = 200_000
DEFAULT_TIME_BUDGET_S = 3600.0
DEFAULT_MAX_DEPTH = 100
#: Statements in a row without simulated time passing (no move, no wait) after which the run counts as a busy loop.
DEFAULT_BUSY_STEPS = 50_000
#: The most values (numbers, bools, strings: a num is one, a robtarget 17) one array may hold in the simulation.
#: A RobotWare task's program memory holds a few MB of data, so a real program stays far below (the corpus's
#: largest array has 2 000 values); a larger declaration ends the run as ``too-large`` instead of allocating it.
MAX_ARRAY_VALUES = 1_000_000
#: Array values created or copied (a declaration's default, an assignment, an IN argument) per statement of the
#: step budget: copying a 1 000 000-value array costs as much as 10 000 statements, so loops of copies end too.
VALUES_PER_STEP = 100
#: Moves simulated per run (each costs milliseconds of kinematics and collision checks); a real production cycle
#: has a few hundred, an endless motion loop used to run 12 000 (18 s, 400 MB) before the time budget ended it.
DEFAULT_MAX_MOVES = 1_000
#: The largest magnitude of RAPID's num (see RL276): larger literals are not simulated.
NUM_MAX = 3.40282347e38

#: Instruction categories of the catalog whose instructions are simulated as no-ops with one note each.
NO_OP_CATEGORIES = frozenset({"file", "socket", "rawbytes", "comm", "sensor"})
#: Instructions that change nothing the simulation models: skipped silently.
SILENT_NO_OPS = frozenset({
    "tpwrite", "tperase", "errwrite", "errlog", "accset", "pathacclim", "worldacclim", "cornerpathwarning",
    "tuneservo", "tunereset", "gripload", "speedrefresh", "motionsup", "pathresol", "tpshow", "uimsgwrite",
    "cirpathmode", "resetretrycount", "skipwarn", "spystart", "spystop", "waitrob",
})
#: Constants the catalog does not list.
EXTRA_CONSTANTS = {"high": 1.0, "low": 0.0}


class SimulationError(RapidlintError):
    """The simulation cannot start: no cell was given, or the cell's robot model cannot be loaded."""


class NotPresent:
    """An optional parameter that was not given: reading or writing it is ERR_NOTPRES."""

    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name

    def get(self) -> Any:
        raise RapidError("ERR_NOTPRES", f"optional parameter {self.name} is not present")

    def set(self, value: Any) -> None:
        raise RapidError("ERR_NOTPRES", f"optional parameter {self.name} is not present")


@dataclass(slots=True)
class RoutineInfo:
    routine: ast.Routine
    module_key: str
    path: str


class Frame:
    """One routine activation."""

    __slots__ = ("info", "locals", "call_stack", "in_handler", "current_error", "routine_name", "path",
                 "module_key")

    def __init__(self, info: RoutineInfo | None, module_key: str, path: str, call_stack: tuple[SourceRef, ...]):
        self.info = info
        self.locals: dict[str, Any] = {}
        self.call_stack = call_stack
        self.in_handler = False
        self.current_error: RapidError | None = None
        self.routine_name = info.routine.name.text if info is not None else None
        self.path = path
        self.module_key = module_key


class ErrorNumbers:
    """ERRNO values: the catalog's ERR_ constants get fixed numbers, BookErrNo books user numbers from 1."""

    def __init__(self, catalog: Any):
        self._by_name: dict[str, int] = {}
        self._names: dict[int, str] = {}
        names = sorted(n for n, d in catalog.data.items() if (d.type or "").lower() == "errnum")
        for i, n in enumerate(names):
            self._by_name[n] = 1001 + i
            self._names[1001 + i] = catalog.data[n].name
        self._next_user = 1

    def number(self, name: str) -> int:
        key = name.lower()
        if key not in self._by_name:
            n = 5000 + len(self._by_name)
            self._by_name[key] = n
            self._names[n] = name.upper()
        return self._by_name[key]

    def is_constant(self, name: str) -> bool:
        return name.lower() in self._by_name

    def book(self, name: str) -> int:
        n = self._next_user
        self._next_user += 1
        self._names[n] = name
        return n

    def name_of(self, number: float) -> str:
        return self._names.get(int(number), f"user error {int(number)}")


class Interpreter:
    """Runs one task; see the module docstring. Use :func:`simulate_files` or :func:`simulate_task`."""

    def __init__(self, files: list["ParsedFile"], cell: Any, robot: Any, catalog: Any, entry: str = "main", *,
                 step_budget: int = DEFAULT_STEP_BUDGET, time_budget_s: float = DEFAULT_TIME_BUDGET_S,
                 max_depth: int = DEFAULT_MAX_DEPTH, max_moves: int = DEFAULT_MAX_MOVES):
        from rapidlint.execution.moves import RobotMotion

        self.files = files
        self.cell = cell
        self.catalog = catalog
        self.entry = entry
        self.step_budget = step_budget
        self.time_budget_s = time_budget_s
        self.max_depth = max_depth
        self.max_moves = max_moves
        self.trace = Trace(cell=cell, robot=robot, entry=entry,
                           initial_joints=tuple(float(j) for j in cell.robot.initial_joints),
                           step_budget=step_budget, time_budget_s=time_budget_s)
        self.types = TypeSystem(catalog)
        self.errors = ErrorNumbers(catalog)
        self.steps = 0
        self._progress_step = 0  # self.steps when simulated time last advanced
        self.busy_steps = min(DEFAULT_BUSY_STEPS, step_budget)
        self.depth = 0
        self.errno = 0.0
        self._noted: set[tuple[str, str]] = set()
        self._current: tuple[ast.Node, Frame] | None = None
        self.routines: dict[str, RoutineInfo] = {}
        self.local_routines: dict[str, dict[str, RoutineInfo]] = {}
        self.globals: dict[str, Var] = {}
        self.module_data: dict[str, dict[str, Var]] = {}
        self._builtin_cache: dict[str, Any] = {}
        self.motion = RobotMotion(self, robot, cell)
        self.cellstate = CellState(cell, self.trace, self.motion.robot_now)
        self._index()
        from rapidlint.execution import instructions

        self._instructions = instructions.INSTRUCTIONS

    # ------------------------------------------------------------------------------------------------- set-up

    def _index(self) -> None:
        for f in self.files:
            for m in f.program.modules:
                mkey = f"{f.path}::{m.name.key}"
                local_r = self.local_routines.setdefault(mkey, {})
                local_d = self.module_data.setdefault(mkey, {})
                for item in m.items:
                    if isinstance(item, ast.RecordDef):
                        self.types.add_record(item.name.text, [(c.name.text, c.type.text) for c in item.components])
                    elif isinstance(item, ast.AliasDef):
                        self.types.add_alias(item.name.text, item.base.text)
                for item in m.items:
                    if isinstance(item, ast.Routine):
                        info = RoutineInfo(item, mkey, f.path)
                        if item.local:
                            local_r[item.name.key] = info
                        else:
                            self.routines.setdefault(item.name.key, info)
                    elif isinstance(item, ast.DataDecl):
                        var = Var(item.name.text, item.type.text.lower(), item.storage)
                        var.state = Var.UNINIT
                        var.init = (item, mkey, f.path)
                        key = item.name.key
                        if item.is_local:
                            local_d.setdefault(key, var)
                        elif key in self.globals:
                            # A PERS declared in two modules is one object (TASK PERS sharing); keep the first.
                            continue
                        else:
                            self.globals[key] = var

    # ---------------------------------------------------------------------------------------------- running

    def run(self) -> Trace:
        trace = self.trace
        info = self.routines.get(self.entry.lower())
        if info is None or info.routine.kind != "PROC":
            trace.termination = Termination.no_entry
            trace.termination_message = f"the task has no PROC {self.entry}"
            self._finish()
            return trace
        old_limit = sys.getrecursionlimit()
        sys.setrecursionlimit(max(old_limit, 40 * self.max_depth + 2000))
        try:
            self.call_routine(info, [], None, info.routine)
            trace.termination = Termination.completed
        except ExitSignal as stop:
            trace.termination = Termination.exit
            trace.termination_message = stop.reason
            trace.termination_source = self._current_ref()
        except BudgetExceeded as over:
            trace.termination = over.kind
            trace.termination_message = over.message
            trace.termination_source = self._current_ref()
        except Blocked as blocked:
            trace.termination = Termination.blocked
            trace.termination_message = blocked.message
            trace.termination_source = self._current_ref()
        except RapidError as err:
            ref = self._error_ref(err)
            if err.entry is not None:
                ref = err.entry.source  # already recorded where it happened (a handler ran and gave up)
            else:
                trace.runtime_errors.append(
                    RapidRuntimeError(err.name, err.message, ref, err.number, handled=False, time=self.now)
                )
            trace.termination = Termination.runtime_error
            trace.termination_message = f"{err.name}: {err.message}"
            trace.termination_source = ref
        except (GotoSignal, RetrySignal, TryNextSignal, ReturnSignal) as stray:
            trace.termination = Termination.exit
            trace.termination_message = f"{type(stray).__name__} outside its context"
            trace.termination_source = self._current_ref()
        finally:
            sys.setrecursionlimit(old_limit)
        self._finish()
        return trace

    def _finish(self) -> None:
        trace = self.trace
        trace.final_joints = tuple(self.motion.joints)
        trace.sim_time_s = self.now
        trace.steps = self.steps
        trace.signals = {self.cellstate.names.get(k, k): v for k, v in self.cellstate.values.items()}

    @property
    def now(self) -> float:
        return self.cellstate.now

    def advance(self, dt: float) -> None:
        """Let ``dt`` seconds of controller time pass (motion, waits)."""
        target = self.cellstate.now + max(0.0, dt)
        if dt > 0.0:
            self._progress_step = self.steps
        if target > self.time_budget_s:
            self.cellstate.advance_to(self.time_budget_s)
            raise BudgetExceeded(Termination.time_budget,
                                 f"more than {self.time_budget_s:g} s of simulated time: an endless cycle?")
        self.cellstate.advance_to(target)

    # ---------------------------------------------------------------------------------------------- notes

    def ref(self, node: ast.Node | None, frame: Frame | None) -> SourceRef:
        if frame is None:
            return SourceRef("", node.span if node is not None else None)
        return SourceRef(frame.path, node.span if node is not None else None, frame.routine_name, frame.call_stack)

    def _current_ref(self) -> SourceRef | None:
        if self._current is None:
            return None
        node, frame = self._current
        return self.ref(node, frame)

    def _error_ref(self, err: RapidError) -> SourceRef:
        if err.origin is not None:
            return self.ref(*err.origin)
        if err.node is not None and err.frame is not None:
            return self.ref(err.node, err.frame)
        return self._current_ref() or SourceRef("", None)

    def note(self, kind: str, subject: str, message: str, node: ast.Node | None, frame: Frame | None,
             once: bool = True, severity: str = "info") -> None:
        key = (kind, subject.lower())
        if once and key in self._noted:
            return
        self._noted.add(key)
        self.trace.notes.append(Note(kind, message, self.ref(node, frame), subject, severity))

    def source_text(self, node: ast.Node, frame: Frame) -> str:
        idx = node.span.index
        for f in self.files:
            if f.path == frame.path or (idx is not None and f.source.lines is idx):
                return f.source.text[node.span.start:node.span.end]
        return ""

    # --------------------------------------------------------------------------------------------- calls

    def find_routine(self, key: str, frame: Frame | None) -> RoutineInfo | None:
        if frame is not None:
            local = self.local_routines.get(frame.module_key)
            if local and key in local:
                return local[key]
        return self.routines.get(key)

    def call_routine(self, info: RoutineInfo, args: list[ast.Argument], caller: Frame | None, node: ast.Node) -> Any:
        """Run a PROC or FUNC with arguments from ``caller``; returns the FUNC's value."""
        routine = info.routine
        if self.depth >= self.max_depth:
            raise BudgetExceeded(Termination.step_budget,
                                 f"more than {self.max_depth} nested calls: endless recursion in {routine.name.text}?")
        stack = caller.call_stack + (self.ref(node, caller),) if caller is not None else ()
        frame = Frame(info, info.module_key, info.path, stack)
        self._bind(routine, args, caller, frame, node)
        for decl in routine.decls:
            frame.locals[decl.name.key] = self._new_var(decl, frame)
        self.depth += 1
        try:
            self.exec_block(routine.body, frame)
            if routine.kind == "FUNC":
                raise RapidError("ERR_FNCNORET", f"function {routine.name.text} ended without RETURN",
                                 self.errors.number("ERR_FNCNORET"), routine.name)
            return None
        except ReturnSignal as ret:
            if routine.kind == "FUNC":
                if ret.value is None:
                    raise RapidError("ERR_FNCNORET", f"function {routine.name.text} returned no value",
                                     self.errors.number("ERR_FNCNORET"), routine.name) from None
                return self.types.coerce(ret.value, routine.return_type.text) if routine.return_type else ret.value
            return None
        except RapidError as err:
            if err.frame is None or err.frame is frame or err.from_handler_of is frame:
                # Not handled in this routine: the caller sees it at its call statement (RETRY there runs the
                # call again); where it really happened stays in ``origin`` for the report.
                if err.origin is None:
                    err.origin = (err.node or routine.name, frame)
                err.from_handler_of = None
                err.frame = caller
                err.node = node
            raise
        finally:
            self.depth -= 1

    def _bind(self, routine: ast.Routine, args: list[ast.Argument], caller: Frame | None, frame: Frame,
              node: ast.Node) -> None:
        positional = [a for a in args if a.kind == "positional"]
        named = {a.name.key: a for a in args if a.kind in ("named", "optional", "switch", "conditional") and a.name}
        pos_i = 0
        for group in routine.params:
            params = [p for p in group.alternatives if isinstance(p, ast.Param)]
            if not params:
                continue
            if not group.optional:
                p = params[0]
                arg = named.get(p.name.key)
                if arg is None and pos_i < len(positional):
                    arg = positional[pos_i]
                    pos_i += 1
                if arg is None:
                    raise RapidError("TYPE", f"argument {p.name.text} of {routine.name.text} is missing", node=node)
                frame.locals[p.name.key] = self._bind_one(p, arg, caller)
                continue
            for p in params:
                arg = named.get(p.name.key)
                if arg is not None and arg.kind == "conditional" and not self.conditional_present(arg, caller):
                    arg = None
                if arg is None:
                    frame.locals[p.name.key] = NotPresent(p.name.text)
                else:
                    frame.locals[p.name.key] = self._bind_one(p, arg, caller)

    def _bind_one(self, p: ast.Param, arg: ast.Argument, caller: Frame | None) -> Any:
        if p.is_switch:
            return Var(p.name.text, "switch", "IN", True)
        if arg.value is None:
            raise RapidError("TYPE", f"argument {p.name.text} has no value")
        if arg.kind == "conditional" and caller is not None:
            # \Par?CallerPar: pass the caller's (present) optional parameter on.
            return caller.locals[arg.value.name.key] if isinstance(arg.value, ast.NameRef) else \
                ValueSlot(self.eval(arg.value, caller))
        if p.mode in ("VAR", "INOUT", "PERS"):
            return self.eval_slot(arg.value, caller)
        value = self.eval(arg.value, caller)
        if isinstance(value, Signal):
            var = Var(p.name.text, p.type.text.lower(), "IN", value)
            return var
        dims = None
        if p.dims and isinstance(value, Array):
            dims = value.dims
        self.charge(value)
        coerced = self.types.coerce(value, p.type.text, dims) if not isinstance(value, Opaque) else value
        return Var(p.name.text, p.type.text.lower(), "IN", copy_value(coerced) if coerced is value else coerced)

    def conditional_present(self, arg: ast.Argument, frame: Frame | None) -> bool:
        if frame is None or not isinstance(arg.value, ast.NameRef):
            return False
        return self.is_present(arg.value.name.key, frame)

    def is_present(self, key: str, frame: Frame) -> bool:
        slot = frame.locals.get(key)
        return slot is not None and not isinstance(slot, NotPresent)

    # -------------------------------------------------------------------------------------------- statements

    def exec_block(self, stmts: list[ast.Stmt], frame: Frame) -> None:
        i = 0
        n = len(stmts)
        while i < n:
            st = stmts[i]
            try:
                self.exec_stmt(st, frame)
                i += 1
            except GotoSignal as jump:
                j = _label_index(stmts, jump.label)
                if j is None:
                    raise
                i = j + 1
            except RapidError as err:
                if not self._handles(err, frame):
                    raise
                action = self._run_handler(err, frame, st)
                if action == "trynext":
                    i += 1

    def _handles(self, err: RapidError, frame: Frame) -> bool:
        if err.name == "TYPE" or err.fatal or frame.in_handler or err.from_handler_of is frame:
            return False
        if err.frame is not None and err.frame is not frame:
            return False
        info = frame.info
        if info is None or info.routine.kind == "TRAP":
            return False
        handler = info.routine.handler("ERROR")
        if handler is None:
            return False
        if err.number is None:
            err.number = self.errors.number(err.name)
        if not handler.errors:
            return True
        for e in handler.errors:
            try:
                if self.as_num(self.eval(e, frame), e) == err.number:
                    return True
            except (RapidError, Unsupported):
                continue
        return False

    def _run_handler(self, err: RapidError, frame: Frame, stmt: ast.Stmt) -> str:
        """Run the routine's ERROR handler for ``err``: ``"retry"`` / ``"trynext"``, or raises.

        RETURN leaves the routine (ReturnSignal); RAISE passes ``err`` on to the caller's handler. An error raised
        by the handler itself, and reaching the handler's end, go to the system error handler, which stops the
        program (RAPID reference manual, Basic characteristics - Error recovery): both become fatal.
        """
        handler = frame.info.routine.handler("ERROR")
        origin = err.origin
        ref = self.ref(*origin) if origin is not None else self.ref(err.node or stmt, frame)
        entry = RapidRuntimeError(err.name, err.message, ref, err.number, handled=True, time=self.now)
        self.trace.runtime_errors.append(entry)
        self.errno = float(err.number or 0)
        frame.current_error = err
        frame.in_handler = True
        try:
            self.exec_block(handler.body, frame)
        except RetrySignal:
            return "retry"
        except TryNextSignal:
            return "trynext"
        except RapidError as again:
            if again is err:  # RAISE: on to the caller's handler
                again.from_handler_of = frame
                raise
            again.fatal = True
            if again.frame is None:
                again.frame = frame
            raise
        finally:
            frame.in_handler = False
            frame.current_error = None
        # The end of the handler: the system error handler reports the error and stops the program.
        entry.handled = False
        entry.message = (f"{err.message}; the ERROR handler of {frame.routine_name} ends without RETRY, TRYNEXT, "
                         "RETURN or RAISE")
        err.fatal = True
        err.entry = entry
        raise err

    def exec_stmt(self, st: ast.Stmt, frame: Frame) -> None:
        self.steps += 1
        if not self.steps & 1023:
            call_budget.poll()  # a cancelled MCP request or a call past its budget stops here
        if self.steps > self.step_budget or self.steps - self._progress_step > self.busy_steps:
            self._current = (st, frame)
            self._out_of_steps()
        self._current = (st, frame)
        handler = _STMT.get(type(st))
        try:
            handler(self, st, frame)
        except Unsupported as u:
            self.note("unsupported", u.subject, u.message + "; the statement was skipped", st, frame)
        except RapidError as err:
            if err.name == "TYPE":
                self.note("invalid", err.message, f"{err.message}; the statement was skipped", st, frame)
                return
            if err.frame is None:
                err.frame = frame
                if err.node is None:
                    err.node = st
            if err.number is None:
                err.number = self.errors.number(err.name)
            raise
        except (TypeError, ValueError, KeyError, IndexError, AttributeError, ZeroDivisionError, OverflowError) as exc:
            # Data of a shape the simulation does not expect (a user record where a built-in one belongs, an
            # aggregate of the wrong size deep in a call): skip the statement rather than stop the whole run.
            self.note("invalid", f"{type(exc).__name__}:{st.span.start}",
                      f"the simulation could not evaluate this statement ({type(exc).__name__}: {exc}); skipped",
                      st, frame)
        except RecursionError:
            raise BudgetExceeded(Termination.too_deep, "blocks or expressions nest deeper than the simulation "
                                 "evaluates") from None

    def _s_assign(self, st: ast.Assignment, frame: Frame) -> None:
        slot = self.eval_slot(st.target, frame)
        value = self.eval(st.value, frame)
        if type(value) is float and type(slot) is Var and type(slot.value) is float and slot.storage != "CONST":
            slot.value = value  # the common case: a num into a num variable
            return
        if isinstance(slot, Var) and slot.storage == "CONST":
            raise RapidError("TYPE", f"assignment to constant {slot.name}")
        target_type = self._slot_type(st.target, frame)
        if target_type is not None:
            dims = None
            if isinstance(slot.get(), Array):
                dims = slot.get().dims
            if isinstance(value, Signal) and self.types.is_numeric(target_type):
                value = self.io_read(value, st, frame)
            value = self.types.coerce(value, target_type, dims)
        elif isinstance(value, list):
            old = slot.get()
            if isinstance(old, Record):
                value = self.types.coerce(value, old.rtype.name)
            elif isinstance(old, Array):
                value = self.types.coerce(value, old.elem_type, old.dims)
        self.charge(value)
        slot.set(copy_value(value))

    def _slot_type(self, target: ast.Expr, frame: Frame) -> str | None:
        """The declared type of an assignment target, when it is cheap to know."""
        if isinstance(target, ast.NameRef):
            v = self.lookup(target.name.key, frame)
            if isinstance(v, Var):
                return v.type_name
            return None
        if isinstance(target, ast.Component):
            base = self.eval(target.base, frame)
            if isinstance(base, Record):
                i = base.rtype.index.get(target.name.key)
                return base.rtype.types[i] if i is not None else None
            return None
        if isinstance(target, ast.Index):
            base = self.eval(target.base, frame)
            if isinstance(base, Array):
                return base.elem_type
        return None

    def _s_proccall(self, st: ast.ProcCall, frame: Frame) -> None:
        key = st.name.key
        info = self.find_routine(key, frame)
        if info is not None:
            if info.routine.kind != "PROC":
                raise RapidError("TYPE", f"{info.routine.name.text} is a {info.routine.kind}, not a PROC")
            self.call_routine(info, st.args, frame, st)
            return
        self.call_builtin_instruction(st.name.text, st.args, frame, st)

    def call_builtin_instruction(self, name: str, args: list[ast.Argument], frame: Frame, st: ast.Node) -> None:
        key = name.lower()
        handler = self._instructions.get(key)
        sig = self.catalog.instruction(name) if self.catalog is not None else None
        if handler is not None:
            handler(self, BoundArgs(self, frame, st, args, sig, sig.name if sig else name), frame, st)
            return
        if key in SILENT_NO_OPS:
            return
        if sig is not None:
            if sig.category in NO_OP_CATEGORIES:
                self.note("unsupported", sig.name, f"{sig.name} ({sig.category} I/O) is not simulated: "
                          "treated as a no-op", st, frame)
                return
            if sig.category == "interrupt":
                self.note("unsupported", sig.name, f"{sig.name}: interrupts and TRAP routines are not simulated",
                          st, frame)
                return
            raise Unsupported(sig.name, f"{sig.name} is not simulated")
        raise Unsupported(name, f"unknown procedure {name}")

    def _s_latecall(self, st: ast.LateCall, frame: Frame) -> None:
        name = self.eval(st.target, frame)
        if not isinstance(name, str):
            raise RapidError("TYPE", "late binding needs a string")
        info = self.find_routine(name.lower(), frame)
        if info is not None and info.routine.kind == "PROC":
            self.call_routine(info, st.args, frame, st)
            return
        if self.catalog is not None and self.catalog.instruction(name) is not None:
            self.call_builtin_instruction(name, st.args, frame, st)
            return
        raise RapidError("ERR_REFUNKPRC", f"late binding to an unknown procedure {name!r}")

    def _s_if(self, st: ast.If, frame: Frame) -> None:
        for br in st.branches:
            if self.cond(br.condition, frame):
                self.exec_block(br.body, frame)
                return
        if st.else_body is not None:
            self.exec_block(st.else_body, frame)

    def _s_compactif(self, st: ast.CompactIf, frame: Frame) -> None:
        if self.cond(st.condition, frame):
            self.exec_stmt(st.statement, frame)

    def _s_for(self, st: ast.For, frame: Frame) -> None:
        start = self.as_num(self.eval(st.start, frame), st.start)
        stop = self.as_num(self.eval(st.stop, frame), st.stop)
        if st.step is not None:
            step = self.as_num(self.eval(st.step, frame), st.step)
        else:
            step = 1.0 if start <= stop else -1.0
        if step == 0.0:
            raise RapidError("ERR_ARGVALERR", "FOR with STEP 0 never ends")
        key = st.var.key
        saved = frame.locals.get(key)
        var = Var(st.var.text, "num", "FOR", start)
        frame.locals[key] = var
        lo, hi = min(start, stop), max(start, stop)
        try:
            i = start
            # The manual's test: the counter lies between the start and end values (either order), inclusive.
            while lo <= i <= hi:
                var.value = i
                self.steps += 1  # each iteration counts, so an empty FOR to 1E9 still ends
                if not self.steps & 1023:
                    call_budget.poll()
                self.exec_block(st.body, frame)
                if self.steps > self.step_budget or self.steps - self._progress_step > self.busy_steps:
                    self._current = (st, frame)
                    self._out_of_steps()
                i = var.value + step
        finally:
            if saved is None:
                frame.locals.pop(key, None)
            else:
                frame.locals[key] = saved

    def _s_while(self, st: ast.While, frame: Frame) -> None:
        while self.cond(st.condition, frame):
            self.steps += 1  # the test itself counts, so an empty endless loop still ends
            self.exec_block(st.body, frame)
            if self.steps > self.step_budget or self.steps - self._progress_step > self.busy_steps:
                self._current = (st, frame)
                self._out_of_steps()

    def _out_of_steps(self) -> None:
        if self.steps > self.step_budget:
            raise BudgetExceeded(Termination.step_budget,
                                 f"more than {self.step_budget} statements executed: an endless loop?")
        raise BudgetExceeded(Termination.step_budget,
                             f"busy loop: {self.busy_steps} statements in a row without the robot moving or "
                             "waiting")

    def _s_test(self, st: ast.Test, frame: Frame) -> None:
        subject = self._plain(self.eval(st.subject, frame), st.subject, frame)
        for case in st.cases:
            for v in case.values:
                if _equal(subject, self._plain(self.eval(v, frame), v, frame)):
                    self.exec_block(case.body, frame)
                    return
        if st.default is not None:
            self.exec_block(st.default, frame)

    def _s_goto(self, st: ast.Goto, frame: Frame) -> None:
        raise GotoSignal(st.label.key, st)

    def _s_label(self, st: ast.Label, frame: Frame) -> None:
        return

    def _s_return(self, st: ast.Return, frame: Frame) -> None:
        raise ReturnSignal(self.eval(st.value, frame) if st.value is not None else None)

    def _s_raise(self, st: ast.Raise, frame: Frame) -> None:
        if st.value is None:
            if frame.in_handler and frame.current_error is not None:
                raise frame.current_error  # to the caller (see _run_handler)
            raise RapidError("TYPE", "RAISE without an error number outside an error handler")
        n = self.as_num(self.eval(st.value, frame), st.value)
        name = self.errors.name_of(n)
        raise RapidError(name, f"RAISE {name}", int(n), st)

    def _s_exit(self, st: ast.Exit, frame: Frame) -> None:
        raise ExitSignal("EXIT")

    def _s_retry(self, st: ast.Retry, frame: Frame) -> None:
        if not frame.in_handler:
            raise RapidError("TYPE", "RETRY outside an error handler")
        raise RetrySignal()

    def _s_trynext(self, st: ast.TryNext, frame: Frame) -> None:
        if not frame.in_handler:
            raise RapidError("TYPE", "TRYNEXT outside an error handler")
        raise TryNextSignal()

    def _s_connect(self, st: ast.Connect, frame: Frame) -> None:
        self.note("unsupported", "CONNECT", "CONNECT: interrupts and TRAP routines are not simulated", st, frame)

    def _s_placeholder(self, st: ast.PlaceholderStmt, frame: Frame) -> None:
        raise Unsupported("placeholder", f"editor placeholder {st.placeholder.text} in the program")

    # ------------------------------------------------------------------------------------------------ data

    def lookup(self, key: str, frame: Frame | None) -> Any:
        """The slot for a name (None when nothing of that name exists)."""
        if frame is not None:
            slot = frame.locals.get(key)
            if slot is not None:
                return slot
            mod = self.module_data.get(frame.module_key)
            if mod is not None:
                var = mod.get(key)
                if var is not None:
                    return self._ready(var) if var.state != Var.READY else var
        var = self.globals.get(key)
        if var is not None:
            return self._ready(var) if var.state != Var.READY else var
        return self._builtin_data(key)

    def _ready(self, var: Var) -> Var:
        if var.state == Var.BUSY:
            raise RapidError("TYPE", f"the initial value of {var.name} depends on itself")
        decl, mkey, path = var.init
        var.state = Var.BUSY
        frame = Frame(None, mkey, path, ())
        try:
            self._init_var(var, decl, frame)
        finally:
            var.state = Var.READY
        return var

    def _new_var(self, decl: ast.DataDecl, frame: Frame) -> Var:
        var = Var(decl.name.text, decl.type.text.lower(), decl.storage)
        self._init_var(var, decl, frame)
        return var

    def _init_var(self, var: Var, decl: ast.DataDecl, frame: Frame) -> None:
        try:
            dims = self._dims(decl, frame)
        except (Unsupported, RapidError) as problem:
            if isinstance(problem, RapidError) and problem.name != "TYPE":
                raise
            # An array size the simulation cannot evaluate (`VAR num a{N};` with N undeclared: RL202 reports it):
            # the data has no value, so statements using it are skipped — not a crash of the whole simulation.
            self.note("unsupported" if isinstance(problem, Unsupported) else "invalid", f"dims {decl.name.text}",
                      f"the size of {decl.name.text}: {problem.message}; statements using it are not simulated",
                      decl, frame)
            var.dims = ()
            var.value = Opaque(decl.type.text.lower())
            return
        var.dims = dims
        try:
            if decl.init is None:
                var.value = self.types.default(decl.type.text, dims)
            else:
                value = self.eval(decl.init, frame)
                if isinstance(value, Signal):
                    var.value = value
                else:
                    var.value = copy_value(self.types.coerce(value, decl.type.text, dims or None))
        except Unsupported as u:
            self.note("unsupported", u.subject, f"{u.message}; {decl.name.text} starts with its type's default",
                      decl, frame)
            var.value = self.types.default(decl.type.text, dims)
        except RapidError as err:
            if err.name != "TYPE":
                raise
            if getattr(err, "out_of_range", False):
                # RL276 reports the number; the data holds no value, so statements using it are skipped rather
                # than run with a default the program never wrote (a zero quaternion, a target at the origin)
                self.note("invalid", f"init {decl.name.text}", f"initial value of {decl.name.text}: {err.message}; "
                          "statements using it are not simulated", decl, frame)
                var.value = Opaque(decl.type.text.lower())
                return
            self.note("invalid", f"init {decl.name.text}",
                      f"initial value of {decl.name.text}: {err.message}; it starts with its type's default",
                      decl, frame)
            var.value = self.types.default(decl.type.text, dims)

    def _builtin_data(self, key: str) -> Any:
        if key in self._builtin_cache:
            return self._builtin_cache[key]
        result: Any = None
        if key in EXTRA_CONSTANTS:
            result = Var(key, "num", "CONST", EXTRA_CONSTANTS[key])
        elif self.cellstate.has(key):
            spec = self.cell.signal(key)
            result = Var(key, f"signal{spec.kind}", "CONST", Signal(self.cellstate.names[key], spec.kind))
        elif key == "errno":
            return None  # read through the interpreter (see _e_nameref)
        elif self.cell.work_object(key) is not None:
            # A work object only the cell defines (the issue: "from the program's own wobjdata, or the cell").
            cw = self.cell.work_object(key)
            u, o = cw.uframe, cw.oframe
            value = [False, True, "", [list(u.pos), list(u.rot)], [list(o.pos), list(o.rot)]]
            result = Var(key, "wobjdata", "PERS", self.types.coerce(value, "wobjdata"))
        else:
            d = self.catalog.datum(key) if self.catalog is not None else None
            if d is not None:
                if d.value is None:
                    if self.types.base(d.type) == "num" and (d.type or "").lower() == "errnum":
                        result = Var(d.name, "errnum", "CONST", float(self.errors.number(d.name)))
                    elif key == "vmax":
                        result = Var(d.name, "speeddata", "CONST",
                                     self.types.coerce([self.motion.vmax_tcp, 500.0, 5000.0, 1000.0], "speeddata"))
                    elif d.type.lower() in ("symnum", "num", "intnum", "btnres", "errtype", "opnum", "tpnum",
                                            "errdomain", "event_type", "handler_type", "exec_level", "inttypes"):
                        result = Var(d.name, d.type.lower(), "CONST", 0.0)
                        self.note("assumption", d.name, f"built-in constant {d.name} has no catalogued value: "
                                  "0 is assumed", None, None)
                    else:
                        result = Var(d.name, d.type.lower(), "CONST", Opaque(d.type.lower()))
                else:
                    result = Var(d.name, d.type.lower(), d.storage.upper(), self.types.coerce(d.value, d.type))
        self._builtin_cache[key] = result
        return result

    def constant(self, name: str, default: float) -> float:
        v = self._builtin_data(name.lower())
        return v.value if isinstance(v, Var) and isinstance(v.value, float) else default

    def storage_of(self, expr: ast.Expr | None, frame: Frame) -> str | None:
        if isinstance(expr, ast.NameRef):
            v = self.lookup(expr.name.key, frame)
            return v.storage if isinstance(v, Var) else None
        return None

    def type_name_of(self, expr: ast.Expr | None, frame: Frame) -> str:
        if isinstance(expr, ast.NameRef):
            v = self.lookup(expr.name.key, frame)
            if isinstance(v, Var):
                return v.type_name
        value = self.eval(expr, frame)
        if isinstance(value, Record):
            return value.rtype.name
        if isinstance(value, bool):
            return "bool"
        if isinstance(value, float):
            return "num"
        if isinstance(value, str):
            return "string"
        return "unknown"

    # ------------------------------------------------------------------------------------------ expressions

    def eval(self, e: ast.Expr, frame: Frame) -> Any:
        return _EXPR[type(e)](self, e, frame)

    def cond(self, e: ast.Expr, frame: Frame) -> bool:
        v = self.eval(e, frame)
        if isinstance(v, bool):
            return v
        raise RapidError("TYPE", "a condition that is not a bool")

    def as_num(self, v: Any, node: ast.Node | None = None, frame: Frame | None = None) -> float:
        if isinstance(v, float):
            return v
        if isinstance(v, bool):
            raise RapidError("TYPE", "a bool where a num is expected")
        if isinstance(v, int):
            return float(v)
        if isinstance(v, Signal):
            return self.io_read(v, node, frame)
        raise RapidError("TYPE", f"{type(v).__name__} where a num is expected")

    def _plain(self, v: Any, node: ast.Node, frame: Frame) -> Any:
        return self.io_read(v, node, frame) if type(v) is Signal else v

    def _e_num(self, e: ast.NumLit, frame: Frame) -> float:
        if not -NUM_MAX <= e.value <= NUM_MAX:  # RL276 reports it; it must not reach the geometry
            err = RapidError("TYPE", f"{e.text} is beyond the range of num")
            err.out_of_range = True  # type: ignore[attr-defined]
            raise err
        return e.value

    def _e_str(self, e: ast.StrLit, frame: Frame) -> str:
        return e.value

    def _e_bool(self, e: ast.BoolLit, frame: Frame) -> bool:
        return e.value

    def _e_nameref(self, e: ast.NameRef, frame: Frame) -> Any:
        key = e.name.key
        slot = frame.locals.get(key)
        if slot is not None:
            return slot.get()
        slot = self.lookup(key, frame)
        if slot is None:
            if key == "errno":
                return self.errno
            raise Unsupported(e.name.text, f"unknown data {e.name.text}")
        return slot.get()

    def _e_paren(self, e: ast.Paren, frame: Frame) -> Any:
        return self.eval(e.inner, frame)

    def _e_aggregate(self, e: ast.Aggregate, frame: Frame) -> list:
        return [self._plain(self.eval(i, frame), i, frame) for i in e.items]

    def _indices(self, e: ast.Index, frame: Frame) -> list[int]:
        out = []
        for ix in e.indices:
            v = self.as_num(self.eval(ix, frame), ix)
            r = round(v)
            if abs(v - r) > 1e-9:
                raise RapidError("ERR_OUTOFBND", f"array index {v:g} is not a whole number")
            out.append(int(r))
        return out

    def _e_index(self, e: ast.Index, frame: Frame) -> Any:
        base = self.eval(e.base, frame)
        if not isinstance(base, Array):
            raise RapidError("TYPE", "indexing data that is not an array")
        return base.items[base.flat_index(self._indices(e, frame))]

    def _e_component(self, e: ast.Component, frame: Frame) -> Any:
        base = self.eval(e.base, frame)
        if not isinstance(base, Record):
            raise RapidError("TYPE", f"component {e.name.text} of data that is not a record")
        i = base.rtype.index.get(e.name.key)
        if i is None:
            raise RapidError("TYPE", f"{base.rtype.name} has no component {e.name.text}")
        return base.values[i]

    def _e_call(self, e: ast.Call, frame: Frame) -> Any:
        key = e.name.key
        info = self.find_routine(key, frame)
        if info is not None:
            if info.routine.kind != "FUNC":
                raise RapidError("TYPE", f"{info.routine.name.text} is not a FUNC")
            self.steps += 1
            return self.call_routine(info, e.args, frame, e)
        fn = builtin_functions.FUNCTIONS.get(key)
        sig = self.catalog.function(e.name.text) if self.catalog is not None else None
        if fn is not None:
            return fn(self, BoundArgs(self, frame, e, e.args, sig, sig.name if sig else e.name.text))
        if sig is not None:
            if sig.category in NO_OP_CATEGORIES:
                self.note("unsupported", sig.name, f"{sig.name} ({sig.category} I/O) is not simulated: it returns "
                          "the default value of its type", e, frame)
                return self.types.default(sig.returns or "num")
            raise Unsupported(sig.name, f"function {sig.name} is not simulated")
        raise Unsupported(e.name.text, f"unknown function {e.name.text}")

    def _e_unary(self, e: ast.Unary, frame: Frame) -> Any:
        v = self._plain(self.eval(e.operand, frame), e.operand, frame)
        if e.op == "NOT":
            if not isinstance(v, bool):
                raise RapidError("TYPE", "NOT of a value that is not a bool")
            return not v
        if isinstance(v, float):
            return -v if e.op == "-" else v
        if isinstance(v, Record) and v.rtype.name == "pos":
            return self.make_pos(tuple(-c for c in pos_of(v))) if e.op == "-" else v
        raise RapidError("TYPE", f"unary {e.op} of {type(v).__name__}")

    def _e_binary(self, e: ast.Binary, frame: Frame) -> Any:
        op = e.op
        if op == "AND" or op == "OR":
            left = self._plain(self.eval(e.left, frame), e.left, frame)
            if not isinstance(left, bool):
                raise RapidError("TYPE", f"{op} of a value that is not a bool")
            if op == "AND" and not left:
                return False
            if op == "OR" and left:
                return True
            right = self._plain(self.eval(e.right, frame), e.right, frame)
            if not isinstance(right, bool):
                raise RapidError("TYPE", f"{op} of a value that is not a bool")
            return right
        a = self.eval(e.left, frame)
        if type(a) is Signal:
            a = self.io_read(a, e.left, frame)
        b = self.eval(e.right, frame)
        if type(b) is Signal:
            b = self.io_read(b, e.right, frame)
        return self.binary(op, a, b)

    def binary(self, op: str, a: Any, b: Any) -> Any:
        fa, fb = isinstance(a, float), isinstance(b, float)
        if fa and fb:
            if op == "+":
                return a + b
            if op == "-":
                return a - b
            if op == "*":
                return a * b
            if op == "/":
                if b == 0.0:
                    raise RapidError("ERR_DIVZERO", "division by zero")
                return a / b
            if op in ("DIV", "MOD"):
                if b == 0.0:
                    raise RapidError("ERR_DIVZERO", f"{op} by zero")
                if a != math.floor(a) or b != math.floor(b):
                    raise RapidError("TYPE", f"{op} needs whole numbers")
                q = math.trunc(a / b)
                return float(q) if op == "DIV" else float(a - q * b)
            if op == "=":
                return a == b
            if op == "<>":
                return a != b
            if op == "<":
                return a < b
            if op == ">":
                return a > b
            if op == "<=":
                return a <= b
            if op == ">=":
                return a >= b
        if op == "=":
            return _equal(a, b)
        if op == "<>":
            return not _equal(a, b)
        if op == "XOR" and isinstance(a, bool) and isinstance(b, bool):
            return a != b
        if isinstance(a, str) and isinstance(b, str) and op == "+":
            if len(a) + len(b) > 80:
                raise RapidError("ERR_STRTOOLNG", f"a string of {len(a) + len(b)} characters (at most 80)")
            return a + b
        ra = isinstance(a, (Record, list))
        rb = isinstance(b, (Record, list))
        if ra or rb:
            return self._record_op(op, a, b)
        raise RapidError("TYPE", f"operator {op} for {type(a).__name__} and {type(b).__name__}")

    def _record_op(self, op: str, a: Any, b: Any) -> Any:
        def kind(v):
            if isinstance(v, Record):
                return v.rtype.name
            if isinstance(v, float):
                return "num"
            if isinstance(v, list):
                return "pos" if len(v) == 3 else "orient" if len(v) == 4 else "aggregate"
            return type(v).__name__

        ka, kb = kind(a), kind(b)
        if ka == "pos" and kb == "pos":
            u = pos_of(a) if isinstance(a, Record) else tuple(a)
            v = pos_of(b) if isinstance(b, Record) else tuple(b)
            if op == "+":
                return self.make_pos((u[0] + v[0], u[1] + v[1], u[2] + v[2]))
            if op == "-":
                return self.make_pos((u[0] - v[0], u[1] - v[1], u[2] - v[2]))
            if op == "*":  # vector product
                return self.make_pos((u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]))
        if ka == "pos" and kb == "num" and op in ("*", "/"):
            u = pos_of(a) if isinstance(a, Record) else tuple(a)
            if op == "/" and b == 0.0:
                raise RapidError("ERR_DIVZERO", "division by zero")
            f = b if op == "*" else 1.0 / b
            return self.make_pos((u[0] * f, u[1] * f, u[2] * f))
        if ka == "num" and kb == "pos" and op == "*":
            v = pos_of(b) if isinstance(b, Record) else tuple(b)
            return self.make_pos((a * v[0], a * v[1], a * v[2]))
        if ka == "orient" and kb == "orient" and op == "*":
            from rapidlint.kinematics.frames import quat_mul

            qa = quat_of(a) if isinstance(a, Record) else tuple(a)
            qb = quat_of(b) if isinstance(b, Record) else tuple(b)
            return self.make_orient(quat_mul(qa, qb))
        raise RapidError("TYPE", f"operator {op} for {ka} and {kb}")

    def _e_placeholder(self, e: ast.Placeholder, frame: Frame) -> Any:
        raise Unsupported("placeholder", f"editor placeholder {e.text} in the program")

    # ----------------------------------------------------------------------------------------------- slots

    def eval_slot(self, e: ast.Expr, frame: Frame) -> Any:
        """The place an expression names (for assignment and reference parameters)."""
        if isinstance(e, ast.NameRef):
            slot = self.lookup(e.name.key, frame)
            if slot is None:
                raise Unsupported(e.name.text, f"unknown data {e.name.text}")
            return slot
        if isinstance(e, ast.Index):
            base = self.eval(e.base, frame)
            if not isinstance(base, Array):
                raise RapidError("TYPE", "indexing data that is not an array")
            return ElemSlot(base, base.flat_index(self._indices(e, frame)))
        if isinstance(e, ast.Component):
            base = self.eval(e.base, frame)
            if not isinstance(base, Record):
                raise RapidError("TYPE", f"component {e.name.text} of data that is not a record")
            i = base.rtype.index.get(e.name.key)
            if i is None:
                raise RapidError("TYPE", f"{base.rtype.name} has no component {e.name.text}")
            return CompSlot(base, i)
        if isinstance(e, ast.Paren):
            return self.eval_slot(e.inner, frame)
        return ValueSlot(self.eval(e, frame))

    # -------------------------------------------------------------------------------------------------- I/O

    def eval_signal(self, e: ast.Expr, frame: Frame) -> Signal:
        """A signal argument; a name the task and the cell do not define is a signal of unknown kind."""
        if isinstance(e, ast.NameRef):
            slot = self.lookup(e.name.key, frame)
            if slot is None:
                self.note("assumption", f"signal {e.name.text}",
                          f"signal {e.name.text} is not defined in the cell: its changes have no effect and "
                          "waits on it are assumed to be satisfied", e, frame)
                return Signal(e.name.text, "unknown")
            v = slot.get()
        else:
            v = self.eval(e, frame)
        if isinstance(v, Signal):
            return v
        if isinstance(v, str):  # AliasIO-style names
            if self.cellstate.has(v):
                return Signal(self.cellstate.names[v.lower()], self.cell.signal(v).kind)
            return Signal(v, "unknown")
        if isinstance(v, Opaque):
            raise Unsupported(f"signal {self.source_text(e, frame)}",
                              f"signal variable {self.source_text(e, frame)} is not connected (AliasIO)")
        raise RapidError("TYPE", "a signal is expected")

    def io_write(self, sig: Signal, value: float, node: ast.Node, frame: Frame, instruction: str, kind: str = "set",
                 segment: int | None = None) -> None:
        """An output change by the program (unknown signals were noted by :meth:`eval_signal` and do nothing)."""
        if sig.kind == "unknown":
            return
        spec = self.cell.signal(sig.name)
        if spec is None:
            return
        if not spec.is_output:
            raise RapidError("TYPE", f"{instruction} writes {sig.name}, which is an input ({spec.kind}) in the cell")
        self.cellstate.write(sig.name, value, self.ref(node, frame), instruction, kind, segment)

    def io_read(self, sig: Signal, node: ast.Node | None, frame: Frame | None) -> float:
        value = self.cellstate.read(sig.name)
        if value is None:
            raise Unsupported(f"signal {sig.name}", f"signal {sig.name} is not defined in the cell; its value is unknown")
        return value

    # -------------------------------------------------------------------------------------------- helpers

    def copy(self, v: Any) -> Any:
        self.charge(v)
        return copy_value(v)

    def charge(self, v: Any) -> None:
        """Count copying ``v`` in the step budget (:data:`VALUES_PER_STEP`); only arrays cost anything."""
        if type(v) is Array and len(v.items) >= VALUES_PER_STEP:
            self.steps += len(v.items) * _leaves(v.items[0]) // VALUES_PER_STEP
            if self.steps > self.step_budget or self.steps - self._progress_step > self.busy_steps:
                self._out_of_steps()

    def _dims(self, decl: ast.DataDecl, frame: Frame) -> tuple[int, ...]:
        """The declared array shape; one the simulation cannot hold ends the run as ``too-large``."""
        sizes = [self.as_num(self.eval(d, frame), d) for d in decl.dims]
        if not sizes:
            return ()
        shown = f"{decl.name.text}{{{', '.join(builtin_functions.format_num(s) for s in sizes)}}}"
        count = 1.0
        for s in sizes:
            if not math.isfinite(s) or s < 1 or s != int(s):
                raise RapidError("TYPE", f"{shown}: an array size must be a whole number from 1 up")
            count *= s
        per = _leaves(self.types.default(decl.type.text)) if count <= MAX_ARRAY_VALUES else 1
        if count * per > MAX_ARRAY_VALUES:
            raise BudgetExceeded(Termination.too_large,
                                 f"{shown} would hold {_count_text(count * per)} values; the simulation holds "
                                 f"arrays of at most {MAX_ARRAY_VALUES} values")
        self.steps += int(count * per) // VALUES_PER_STEP  # creating the elements is work like copying them
        return tuple(int(s) for s in sizes)

    def make_pos(self, p) -> Record:
        return Record(self.types.record_type("pos"), [float(p[0]), float(p[1]), float(p[2])])

    def make_orient(self, q) -> Record:
        return Record(self.types.record_type("orient"), [float(c) for c in q])

    def make_pose(self, p) -> Record:
        return Record(self.types.record_type("pose"), [self.make_pos(p[0]), self.make_orient(p[1])])

    def pose_value(self, r: Record):
        return (pos_of(r.values[0]), self.normalized_quat(quat_of(r.values[1]), r.rtype.name))

    def normalized_quat(self, q, what: str):
        n = math.sqrt(sum(c * c for c in q))
        if n < 1e-9:
            raise RapidError("ERR_ARGVALERR", f"{what}: a zero quaternion")
        return tuple(c / n for c in q)

    def value_text(self, v: Any, limit: int = 1000) -> str:
        """RAPID's text of a value (ValToStr, TPWrite), cut after ``limit`` characters: a RAPID string holds 80,
        and an array of a million elements must not become a string of megabytes."""
        out: list[str] = []
        size = 0
        for piece in self._text_pieces(v):
            out.append(piece)
            size += len(piece)
            if size >= limit:
                break
        self.steps += len(out) // 10  # formatting is work: a loop of ValToStr on a big array ends like a busy loop
        return "".join(out)[:limit]

    def _text_pieces(self, v: Any):
        if isinstance(v, (Record, Array)):
            items = v.values if isinstance(v, Record) else v.items
            yield "["
            for i, x in enumerate(items):
                if i:
                    yield ","
                yield from self._text_pieces(x)
            yield "]"
        else:
            yield self._atom_text(v)

    def _atom_text(self, v: Any) -> str:
        if isinstance(v, bool):
            return "TRUE" if v else "FALSE"
        if isinstance(v, float):
            return builtin_functions.format_num(v)
        if isinstance(v, str):
            return '"' + v + '"'
        if isinstance(v, Signal):
            return v.name
        return ""

    def clock_read(self, clock: Any) -> float:
        if not isinstance(clock, Opaque):
            raise RapidError("TYPE", "ClkRead needs a clock")
        st = clock.state
        total = st.get("total", 0.0)
        if st.get("running"):
            total += self.now - st.get("since", self.now)
        return total


def _count_text(n: float) -> str:
    return f"{n:.0f}" if n < 1e15 else f"about {n:.1e}"


def _leaves(v: Any) -> int:
    """How many atomic values (numbers, bools, strings …) ``v`` holds: a num 1, a pos 3, a robtarget 17."""
    if type(v) is Record:
        return sum(_leaves(x) for x in v.values)
    if type(v) is Array:
        return len(v.items) * _leaves(v.items[0]) if v.items else 0
    return 1


def _label_index(stmts: list[ast.Stmt], label: str) -> int | None:
    for i, s in enumerate(stmts):
        if isinstance(s, ast.Label) and s.name.key == label:
            return i
    return None


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, Record) and isinstance(b, Record):
        return len(a.values) == len(b.values) and all(_equal(x, y) for x, y in zip(a.values, b.values))
    if isinstance(a, Record) and isinstance(b, list):
        return len(a.values) == len(b) and all(_equal(x, y) for x, y in zip(a.values, b))
    if isinstance(a, list) and isinstance(b, Record):
        return _equal(b, a)
    if isinstance(a, Array) and isinstance(b, Array):
        return a.dims == b.dims and all(_equal(x, y) for x, y in zip(a.items, b.items))
    if isinstance(a, bool) != isinstance(b, bool):
        raise RapidError("TYPE", "comparing a bool with a value that is not a bool")
    return a == b


_STMT = {
    ast.Assignment: Interpreter._s_assign,
    ast.ProcCall: Interpreter._s_proccall,
    ast.LateCall: Interpreter._s_latecall,
    ast.If: Interpreter._s_if,
    ast.CompactIf: Interpreter._s_compactif,
    ast.For: Interpreter._s_for,
    ast.While: Interpreter._s_while,
    ast.Test: Interpreter._s_test,
    ast.Goto: Interpreter._s_goto,
    ast.Label: Interpreter._s_label,
    ast.Return: Interpreter._s_return,
    ast.Raise: Interpreter._s_raise,
    ast.Exit: Interpreter._s_exit,
    ast.Retry: Interpreter._s_retry,
    ast.TryNext: Interpreter._s_trynext,
    ast.Connect: Interpreter._s_connect,
    ast.PlaceholderStmt: Interpreter._s_placeholder,
}

_EXPR = {
    ast.NumLit: Interpreter._e_num,
    ast.StrLit: Interpreter._e_str,
    ast.BoolLit: Interpreter._e_bool,
    ast.NameRef: Interpreter._e_nameref,
    ast.Index: Interpreter._e_index,
    ast.Component: Interpreter._e_component,
    ast.Call: Interpreter._e_call,
    ast.Aggregate: Interpreter._e_aggregate,
    ast.Unary: Interpreter._e_unary,
    ast.Binary: Interpreter._e_binary,
    ast.Paren: Interpreter._e_paren,
    ast.Placeholder: Interpreter._e_placeholder,
}


# ------------------------------------------------------------------------------------------------- entry points


def robot_model_for(cell: Any) -> Any:
    """The cell's robot model, with the MOC.cfg joint bounds applied when the cell has them."""
    from rapidlint.kinematics.models import KinematicsError, RobotModel, load_robot

    robot = cell.robot
    try:
        if robot.model is not None:
            model = load_robot(robot.model)
        else:
            path = Path(robot.model_file)
            if not path.is_absolute() and cell.source:
                path = Path(cell.source).parent / path
            model = load_robot(path)
    except KinematicsError as exc:
        raise SimulationError(f"cell robot: {exc}") from exc
    bounds = robot.joint_bounds_override
    if bounds:
        data = model.model_dump()
        limits = list(data["joint_limits"])
        for axis, (lo, hi) in bounds.items():
            limits[axis - 1] = {"lower": lo, "upper": hi}
        data["joint_limits"] = limits
        model = RobotModel.model_validate(data)
    return model


def simulate_files(files: list["ParsedFile"], cell: Any, *, entry: str = "main", catalog: Any = None,
                   robot: Any = None, step_budget: int = DEFAULT_STEP_BUDGET,
                   time_budget_s: float = DEFAULT_TIME_BUDGET_S, max_depth: int = DEFAULT_MAX_DEPTH,
                   max_moves: int = DEFAULT_MAX_MOVES) -> Trace:
    """Simulate the task made of ``files`` in ``cell`` from PROC ``entry``."""
    if cell is None:
        raise SimulationError("the execution tier needs a cell description (--cell CELL.yaml)")
    if catalog is None:
        from rapidlint.catalog import load_catalog

        catalog = load_catalog()
    if robot is None:
        robot = robot_model_for(cell)
    ip = Interpreter(files, cell, robot, catalog, entry, step_budget=step_budget, time_budget_s=time_budget_s,
                     max_depth=max_depth, max_moves=max_moves)
    return ip.run()


def simulate_task(tctx: "TaskContext", **options: Any) -> Trace:
    """:func:`simulate_files` for a rule's task context (cell from ``tctx.inputs["cell"]``)."""
    cell = tctx.inputs.get("cell")
    entry = getattr(tctx.task, "entry", None) or getattr(tctx.config, "entry", None) or "main"
    return simulate_files(list(tctx.task.files), cell, entry=entry, catalog=tctx.catalog, **options)
