"""The runs a figure needs, made when missing or stale.

A RunSpec is one apibrm command with its config (a path in the source tree), its --set overrides, its
seed and its own flags. The store keeps each run in OUT/runs/<mode>/<key>/ with the request that made
it beside it (<key>.request.json) and how long it took to make (<key>.made.json: wall seconds, the
--threads given and the machine's cores; not part of the run, so it never makes a run stale). A run
is stale, and made again, when
  - its folder or manifest.json is missing,
  - the manifest's apibrm_version is not this binary's (apibrm --version),
  - the manifest's config_hash is not the hash the request's config resolves to now (apibrm config),
  - or the recorded request is not this one (a figure script changed its flags).
"""
import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field

from .tables import RunFolder


@dataclass(frozen=True)
class RunSpec:
    key: str                 # the folder name, shared by every figure that asks for the same run
    command: tuple           # ("run",), ("compare",), ("check", "rate"), ("reference",)
    config: str = None       # a config path relative to the source tree, or None
    sets: tuple = ()         # KEY=VALUE overrides, in order
    seed: int = None         # --seed (run, reference and the checks that take one)
    flags: tuple = ()        # the command's own flags, e.g. ("--algorithms", "api_brm", "--seeds", "1-10")
    threads: bool = True     # the command takes --threads
    describe: str = ""       # one line for the progress output and the README

    def config_args(self, source):
        args = [os.path.join(source, self.config)] if self.config else []
        for kv in self.sets:
            args += ["--set", kv]
        if self.seed is not None:
            args += ["--seed", str(self.seed)]
        return args

    def request(self):
        return {"command": list(self.command), "config": self.config, "sets": list(self.sets), "seed": self.seed,
                "flags": list(self.flags)}


class RunError(RuntimeError):
    pass


@dataclass
class RunStore:
    binary: str
    source: str
    root: str                # OUT/runs/<mode>
    threads: int = 0
    version: str = ""
    made: list = field(default_factory=list)

    def __post_init__(self):
        os.makedirs(self.root, exist_ok=True)
        self.version = self._apibrm(["--version"]).strip().split()[-1]

    def _apibrm(self, args):
        p = subprocess.run([self.binary] + args, capture_output=True, text=True)
        if p.returncode != 0:
            last = (p.stderr.strip().splitlines() or ["(no message)"])[-1]
            raise RunError(f"apibrm {' '.join(args[:2])}: exit {p.returncode}: {last}")
        return p.stdout

    def folder(self, spec):
        return os.path.join(self.root, spec.key)

    def expected_hash(self, spec):
        if spec.config is None and not spec.sets:
            return None
        return json.loads(self._apibrm(["config"] + spec.config_args(self.source)))["config_hash"]

    def staleness(self, spec):
        """Why the run must be made (None: it is current)."""
        folder = self.folder(spec)
        manifest = os.path.join(folder, "manifest.json")
        if not os.path.exists(manifest):
            return "missing"
        with open(manifest) as f:
            m = json.load(f)
        if m.get("apibrm_version") != self.version:
            return f"made by apibrm {m.get('apibrm_version')}, this is {self.version}"
        want = self.expected_hash(spec)
        # A command that changes the config it was given (check bound sets api.iterations from --max-k)
        # records the given config's hash as request_config_hash.
        have = m.get("request_config_hash", m.get("config_hash"))
        if want is not None and have != want:
            return f"config hash {have}, the request resolves to {want}"
        try:
            with open(folder + ".request.json") as f:
                if json.load(f) != spec.request():
                    return "made by another request"
        except FileNotFoundError:
            return "no request record"
        return None

    def making_time(self, spec):
        """The recorded making time of the run ({"seconds", "threads", "cores"}), or None."""
        try:
            with open(self.folder(spec) + ".made.json") as f:
                return json.load(f)
        except (FileNotFoundError, json.JSONDecodeError):
            return None

    def ensure(self, spec, index, total):
        """The run's folder, made first if it is missing or stale; one progress line either way."""
        why = self.staleness(spec)
        label = f"figures: [{index}/{total}] {spec.key}"
        if why is None:
            print(f"{label}: current, kept", file=sys.stderr, flush=True)
            return RunFolder(spec.key, self.folder(spec))
        print(f"{label}: {why}; running {spec.describe or ' '.join(spec.command)} ...", file=sys.stderr, flush=True)
        args = list(spec.command) + spec.config_args(self.source) + list(spec.flags)
        if spec.threads:
            args += ["--threads", str(self.threads)]
        args += ["--out", self.folder(spec), "--overwrite"]
        t0 = time.time()
        log = self.folder(spec) + ".log"
        with open(log, "w") as out:
            p = subprocess.run([self.binary] + args, stdout=out, stderr=subprocess.STDOUT)
        if p.returncode != 0:
            with open(log) as f:
                lines = f.read().strip().splitlines() or ["(no output)"]
            raise RunError(f"{spec.key}: apibrm {' '.join(spec.command)} exited {p.returncode}: {lines[-1]} (log: {log})")
        seconds = time.time() - t0
        with open(self.folder(spec) + ".request.json", "w") as f:
            json.dump(spec.request(), f, indent=1)
        with open(self.folder(spec) + ".made.json", "w") as f:
            json.dump({"seconds": round(seconds, 1), "threads": self.threads, "cores": os.cpu_count()}, f)
        self.made.append(spec.key)
        print(f"{label}: made in {seconds:.1f} s", file=sys.stderr, flush=True)
        return RunFolder(spec.key, self.folder(spec))


def seed1_run(config, quick, quick_sets, full_sets=(), note=""):
    """`apibrm run experiments/configs/CONFIG.toml --seed 1`, with quick_sets under --quick, else full_sets."""
    return RunSpec(f"{config}.seed1", ("run",), f"experiments/configs/{config}.toml", quick_sets if quick else full_sets, seed=1,
                   describe=f"apibrm run {config}.toml --seed 1{note}")
