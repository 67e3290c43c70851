"""Sinew: musculoskeletal multibody analysis with exact NGV muscle wrapping.

The Python face of Sinew's C++ engine (Simbody bodies, Thelen 2003 muscles on
exact shortest paths over smooth wrapping surfaces, Scholz et al. 2015):
numpy arrays in, numpy arrays out, no files needed between the steps.

    import sinew
    m = sinew.Model(sinew.data_path("arm26/arm26.osim"))
    r = sinew.id(m, motion=sinew.data_path("arm26/arm26_InverseKinematics.mot"))
    a = r.tables["StaticOptimization_activation"]     # .time, .columns, .data
    R = m.moment_arms(q)                                # (frames, coordinates, muscles)

Units are SI throughout: q in radians (rotational) and metres (translational),
in the order of ``Model.coordinates``; lengths and moment arms in metres;
forces in newtons, moments in newton metres; time in seconds.

Contents
--------
Model        an .osim model: names, muscle_lengths, moment_arms, inverse_dynamics
id           the ``sinew id`` pipeline (ID, muscle analysis, SO, joint reactions)
kinematics   q, qdot, qddot of a motion at the frames ``sinew id`` analyses
wrap         one NGV wrapping scene (``sinew wrap --json``)
simulate     forward simulation (``sinew simulate``)
batch        many id trials in worker processes (``sinew batch``)
run_tool     an OpenSim setup file (``sinew run-tool``)
Table        a result table (time, columns, data; to_pandas)
read_table   read a .sto / .mot file into a Table
IdResult     what id returns (tables, summary, write)
Error        raised for every bad input or failed operation; the message names
             the file, line, element or argument and what was expected
data_path    path of a bundled data file (data/ of the source tree)

Threads: every long call releases the GIL. One Model may be used from several
threads at once (each call takes its own engine workspace; results depend only
on the arguments). Calls of ``id`` (and in-process ``batch``) run one at a time
per process, because Ipopt's MUMPS solver is not thread-safe; use ``batch``
(worker processes) for parallel trials.
"""

import os as _os
from collections import namedtuple as _namedtuple

from ._sinew import Error, Model, data_path, run_tool, wrap, __version__  # noqa: F401
from . import _sinew

for _f in (Error, Model, data_path, run_tool, wrap):  # help() and tracebacks show sinew.X, not sinew._sinew.X
    _f.__module__ = __name__

__all__ = ["Error", "Model", "Table", "IdResult", "Kinematics", "id", "kinematics", "wrap", "simulate",
           "batch", "run_tool", "read_table", "data_path", "__version__"]


class Table:
    """One result table, as a ``sinew id`` .sto file holds it.

    Attributes
    ----------
    name : str
        The table's name (first header line of the .sto file).
    time : numpy.ndarray, shape (rows,)
        Time of each row [s].
    columns : list of str
        Column labels (without "time").
    data : numpy.ndarray, shape (rows, len(columns)), float64
        The values, in the units of the table (see ``sinew.id``).
    in_degrees : bool or None
        For a table read from a file: its inDegrees header flag (None if absent).
    """

    def __init__(self, name, columns, time, data, in_degrees=None):
        self.name = name
        self.in_degrees = in_degrees
        self.columns = list(columns)
        self.time = time
        self.data = data

    def __getitem__(self, column):
        """The column named `column` as a 1-D array (rows,); KeyError naming the columns otherwise."""
        try:
            j = self.columns.index(column)
        except ValueError:
            raise KeyError(f"{self.name}: no column {column!r}; columns are {self.columns}") from None
        return self.data[:, j]

    def __len__(self):
        return len(self.time)

    def to_pandas(self):
        """A pandas.DataFrame indexed by time [s] with one column per label (needs pandas)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Table.to_pandas needs pandas (Debian: apt-get install python3-pandas)") from e
        return pandas.DataFrame(self.data, index=pandas.Index(self.time, name="time"), columns=self.columns)

    def __repr__(self):
        return f"<sinew.Table {self.name!r}: {self.data.shape[0]} rows x {len(self.columns)} columns>"


class IdResult:
    """What ``sinew.id`` returns.

    Attributes
    ----------
    tables : dict of str -> Table
        Keyed by the ``sinew id`` file stem without the model prefix:
        ``inverse_dynamics`` (<coord>_moment [N m] / <coord>_force [N]),
        ``MuscleAnalysis_Length``, ``MuscleAnalysis_LengtheningSpeed`` [m, m/s],
        ``MuscleAnalysis_FiberLength`` [m], ``MuscleAnalysis_PennationAngle`` [rad],
        ``MuscleAnalysis_MomentArm_<coord>`` [m] (one per coordinate),
        ``Wrapping_diagnostics``, ``StaticOptimization_activation`` (muscle
        activations, reserve controls) and ``StaticOptimization_force`` [N, N m]
        (when SO ran), ``JointReaction_ReactionLoads`` (forces [N], moments
        [N m], points [m], in the frame asked for).
    summary : dict
        The ``sinew id --json`` summary: frames, lowpass_hz, static_optimization
        {ran, failed_frames, ...}, path_failures, max_path_error,
        peak_reactions {joint: max |F| [N]}, warnings, timing_s {...}.
    notices : list of str
        What ``sinew id`` would have printed as notices (degrees rule, states file).
    """

    def __init__(self, run):
        self._run = run
        self.tables = {key: Table(name, labels, time, data) for key, name, labels, time, data in run.tables()}
        self.summary = run.summary()
        self.notices = list(run.notices)

    def write(self, directory, format="sto"):
        """Write exactly the files ``sinew id --out directory [--format csv]`` writes.

        The tables as .sto (or .csv), named <model>_<key> as the CLI names them,
        plus summary.json (without timings), all written into a temporary folder
        and renamed into place. Returns the list of file names written.
        """
        return self._run.write(_os.fspath(directory), format)

    def __repr__(self):
        return (f"<sinew.IdResult: {self.summary['frames']} frames, {len(self.tables)} tables, "
                f"SO {'ran' if self.summary['static_optimization']['ran'] else 'not run'}>")


Kinematics = _namedtuple("Kinematics", ["time", "q", "qdot", "qddot", "notices"])
Kinematics.__doc__ = """q, qdot, qddot of a motion at the frames ``sinew id`` analyses.

time (frames,) [s]; q (frames, n_coordinates) [rad or m]; qdot [rad/s or m/s];
qddot [rad/s^2 or m/s^2], in ``Model.coordinates`` order; notices: list of str."""


def read_table(path):
    """Read an OpenSim .sto / .mot file (either header dialect, OpenSim 4 tables) into a Table.

    Values as in the file (angles stay in degrees if the file is in degrees; the
    Table's ``in_degrees`` attribute holds the header's flag, None if absent).
    Raises sinew.Error naming the file and line for a malformed file.
    """
    (name, labels, time, data), in_degrees = _sinew._read_storage(path)
    return Table(name, labels, time, data, in_degrees)


def _degrees_arg(motion, in_degrees):
    """in_degrees as given, else a Table's header flag."""
    if in_degrees is None and isinstance(motion, Table):
        return motion.in_degrees
    return in_degrees


def _motion_arg(motion):
    """A motion path, Table or dict {'time': ..., column: ...} as _sinew expects it."""
    if isinstance(motion, Table):
        return (list(motion.columns), motion.time, motion.data)
    if isinstance(motion, tuple):
        raise Error("motion: expected a path, a sinew.Table or a dict {'time': ..., column: ...}")
    if isinstance(motion, dict):
        if "time" not in motion:
            raise Error("motion: a dict needs a 'time' entry (rows,) [s] besides its columns")
        import numpy
        columns = [k for k in motion if k != "time"]
        data = numpy.column_stack([numpy.asarray(motion[k], dtype=float) for k in columns]) if columns else \
            numpy.zeros((len(motion["time"]), 0))
        return (columns, numpy.asarray(motion["time"], dtype=float), data)
    return motion


def id(model, motion, *, lowpass="auto", reserves=None, external_loads=None, start=None, end=None,
       criterion="physiological", exponent=2.0, passive=False, static_optimization=True, joints="all",
       reactions_on="child", reactions_in="ground", in_degrees=None, opensim_cylinders=None):
    """Run the ``sinew id`` pipeline in memory; the same numbers as the CLI, to the last bit.

    Kinematics (OpenSim's padding, low-pass filter and quintic splines), per
    frame the NGV muscle paths, lengths, speeds, exact moment arms and inverse
    dynamics, static optimization (Ipopt) over all frames, then joint reactions
    with the optimized muscle forces.

    Parameters (the ``sinew id`` options)
    ----------
    model : sinew.Model or path
        The .osim model (a Model's description is copied; the model is not changed).
    motion : path, Table or dict
        Coordinates over time: a .mot/.sto file (degrees rule: `in_degrees`, else
        the header's inDegrees, else .mot = degrees, .sto = radians), a Table, or a
        dict {'time': (rows,) [s], <coordinate>: (rows,), ...} (radians and metres
        unless in_degrees=True).
    lowpass : float, None or 'auto'
        Low-pass cutoff [Hz] for the coordinates; None: no filter. 'auto' (the
        CLI's default): 6 Hz, but a states file (/speed columns) is used
        unfiltered with its own speeds.
    reserves : path, optional
        Reserve actuator file (CoordinateActuators; Point/TorqueActuators join the model).
    external_loads : path, optional
        OpenSim ExternalLoads XML (ground reactions), its data file relative to it.
    start, end : float, optional
        Time range [s] of the analysed frames.
    criterion : 'physiological' or 'nonphysiological'
        Muscle force model in SO (force-length-velocity on/off).
    exponent : float
        SO activation exponent p >= 1.
    passive : bool
        Passive fibre force in SO (default off, as OpenSim's SO).
    static_optimization : bool
        False: skip SO (reactions with zero muscle force), as ``--no-so``.
    joints : 'all', 'j1,j2' or list of str
        Joints whose reactions are computed.
    reactions_on : 'child' or 'parent';  reactions_in : 'ground', 'child' or 'parent'
    in_degrees : bool, optional
        Override the motion's angle unit.
    opensim_cylinders : bool, optional
        OpenSim's one-sided, finite WrapCylinder (default: a Model's setting, else False).

    Returns
    -------
    IdResult
        .tables (dict of Table), .summary (dict), .notices, .write(directory).

    Raises sinew.Error naming the file, column or coordinate when inputs do not
    fit together (before any computation). Releases the GIL; id calls from
    several threads run one at a time.
    """
    run = _sinew._run_id(model, _motion_arg(motion), lowpass, reserves, external_loads, start, end, criterion,
                         float(exponent), bool(passive), bool(static_optimization), joints, reactions_on,
                         reactions_in, _degrees_arg(motion, in_degrees), opensim_cylinders)
    return IdResult(run)


def kinematics(model, motion, *, lowpass="auto", start=None, end=None, in_degrees=None):
    """q, qdot, qddot of `motion` at the frames ``sinew id`` analyses (OpenSim's preprocessing).

    model: sinew.Model or .osim path; motion, lowpass, start, end, in_degrees as
    in ``sinew.id``. Returns Kinematics(time (frames,) [s], q, qdot, qddot
    (frames, n_coordinates) [rad, rad/s, rad/s^2 or m, m/s, m/s^2] in
    ``model.coordinates`` order, notices). ``model.inverse_dynamics(k.q, k.qdot,
    k.qddot)`` equals id's inverse_dynamics table; ``model.muscle_lengths(k.q)`` its
    MuscleAnalysis_Length table.
    """
    if not isinstance(model, Model):
        model = Model(model)
    time, q, qdot, qddot, notices = _sinew._kinematics(model, _motion_arg(motion), lowpass, start, end,
                                                         _degrees_arg(motion, in_degrees))
    return Kinematics(time, q, qdot, qddot, notices)


def simulate(scene=None, *, out=None, end=None, accuracy=None, integrator=None, model=None, controls=None,
             initial_states=None, start=0.0, tendon="", activations=False, so_force_model=False, so_passive=False,
             fiber_lengths_from_states=False, reserve_forces=None, reserves=None):
    """Forward simulation, as ``sinew simulate`` (docs/simulate.md).

    Scene run: ``simulate(scene, out=dir, end=None, accuracy=None, integrator=None)``
      scene: a scene dict (the JSON schema) or a JSON file; point masses, fixed and
      prescribed bodies, elastic cables over NGV surfaces. Writes states.sto,
      cables.sto, paths.json, summary.json into `out` (required) and returns the
      run statistics: sim_time [s], wall_seconds, real_time_factor, steps_taken,
      steps_attempted, error_test_failures, output_frames, wrap {solves, failures,
      newton_iterations, accepted, lift_offs, touch_downs, seconds}.
      integrator: 'rkm', 'rkf', 'rk3' or 'verlet'.

    Muscle-driven run: ``simulate(model=M.osim, controls=C.sto|C.xml, ...)``
      initial_states (.sto), start, end [s] (default start + 1), tendon
      ('rigid', 'elastic' or '' = as the model), activations (controls are
      activations), so_force_model, so_passive, fiber_lengths_from_states,
      reserve_forces (an SO force table) with reserves (its actuator file),
      accuracy. Returns a dict with 'states' (a Table: q, u, activations, work,
      energies), steps, rejected, evaluations, work [J], energy_change [J],
      fiber_work [J], tendon_energy_change [J], wall_seconds, ...; with `out`
      also writes out/states.sto.

    Ctrl-C (main thread) stops the run after its current step; the outputs hold
    the frames so far, then KeyboardInterrupt is raised. Releases the GIL.
    """
    if model is not None:
        if scene is not None:
            raise Error("simulate: give a scene or model=/controls=, not both")
        if controls is None:
            raise Error("simulate: model= needs controls= (excitations .sto or ControlSet .xml)")
        r = _sinew._simulate_model(model, controls, initial_states, float(start), end, tendon, activations,
                                   so_force_model, so_passive, fiber_lengths_from_states, reserve_forces, reserves,
                                   accuracy, out)
        r["states"] = Table(*r["states"])
    else:
        if scene is None:
            raise Error("simulate: give a scene (dict or JSON file) or model=/controls=")
        if out is None:
            raise Error("simulate: a scene run writes its files: give out=directory")
        r = _sinew._simulate_scene(scene, out, end, accuracy, integrator)
    if r["interrupted"]:
        raise KeyboardInterrupt(f"sinew.simulate interrupted; {r['out']} holds the frames up to the stop")
    return r


def batch(manifest=None, *, out, model=None, motions=None, reserves=None, start=None, end=None, lowpass=6.0,
          criterion="physiological", exponent=2.0, jobs=None, force=False, in_process=False, report=True):
    """The id pipeline over many trials in worker processes, as ``sinew batch`` (docs/batch.md).

    Trials from `manifest` (CSV: trial,model,motion,reserves,start,end,lowpass,
    criterion,exponent,...) or from `model` and `motions` (a list of motion files)
    with reserves, start, end [s], lowpass [Hz] or None, criterion, exponent.
    Writes out/<trial>/ (the sinew id files), out/summary.csv, out/summary.json
    and out/report.html (report=True). Trials with unchanged inputs are skipped
    unless force=True. jobs: worker processes (default: CPU count); in_process:
    run the trials one after another in this process.

    Returns a dict: trials [{trial, status ('ok', 'solver-failures', 'failed', 'skipped'), error,
    frames, so_failures, path_failures, wall_s, out}], failed, skipped, solver_failures, wall_s, out.
    A failing trial is recorded, not raised. Ctrl-C (main thread) stops after the
    running trials (finished ones kept) and raises KeyboardInterrupt.
    """
    if jobs is None:
        jobs = max(1, _os.cpu_count() or 1)
    r = _sinew._batch(manifest, model, motions, reserves, start, end, lowpass, criterion, float(exponent), out,
                      int(jobs), force, in_process, report)
    if r["interrupted"]:
        raise KeyboardInterrupt(f"sinew.batch interrupted; finished trials are kept in {r['out']}")
    return r
