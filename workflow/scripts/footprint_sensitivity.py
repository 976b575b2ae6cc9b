"""footprint_sensitivity stage: the pipeline's footprint beside the variants -> sensitivity.csv."""
from awjpipe.twoscale.sensitivity import default_row, table_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
i = sm.input
table_stage(default_row(f"{sm.params.default} (pipeline)", i.two_b, i.two_c, i.two_fit,
                        i.calibration), i.points, sm.output[0])
