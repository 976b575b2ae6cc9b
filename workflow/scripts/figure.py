"""One figure: params.figure names the plotting function (in awjpipe.plots.figures,
checks or performance), params.args its extra arguments."""
from awjpipe.plots import checks, figures, performance

sm = snakemake  # noqa: F821 (injected by Snakemake)
draw = next(getattr(m, sm.params.figure) for m in (figures, checks, performance)
            if hasattr(m, sm.params.figure))
draw(sm.input.data, sm.output[0], **sm.params.get("args", {}))
