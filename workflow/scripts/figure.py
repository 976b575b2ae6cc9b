"""One figure: params.figure names the plotting function, params.args its extra arguments."""
from awjpipe.plots import figures

sm = snakemake  # noqa: F821 (injected by Snakemake)
getattr(figures, sm.params.figure)(sm.input.data, sm.output[0], **sm.params.get("args", {}))
