"""coupled_evolve stage: one case point's pit with the footprint following it."""
import os
from pathlib import Path

sm = snakemake  # noqa: F821 (injected by Snakemake)
# the later stages' flow runs in this process: its threads are the rule's (as the flow
# rule's shell sets them), before numba starts
os.environ["NUMBA_NUM_THREADS"] = str(sm.threads)

from awjpipe.twoscale.coupling import coupled_evolve_stage  # noqa: E402

i, p = sm.input, sm.params
coupled_evolve_stage(Path(i.run).parent, Path(i.flow).parent, i.footprint, i.table,
                     i.calibration, p.process, p.fidelity, p.analysis, sm.wildcards.case,
                     int(sm.wildcards.stages), Path(sm.output[0]).parent, *sm.output[:2])
