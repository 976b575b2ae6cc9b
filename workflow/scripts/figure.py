"""One figure: params.figure names the plotting function (in awjpipe.plots.figures or
awjpipe.plots.checks), params.args its extra arguments."""
from awjpipe.plots import checks, figures

sm = snakemake  # noqa: F821 (injected by Snakemake)
draw = getattr(figures, sm.params.figure, None) or getattr(checks, sm.params.figure)
draw(sm.input.data, sm.output[0], **sm.params.get("args", {}))
