"""The paper's conclusions with verdicts computed from the data, one column per model."""
from awjpipe.analysis.claims import evaluate_models, with_fractions, write_claims
from awjpipe.twoscale.uncertainty import claim_fractions

sm = snakemake  # noqa: F821 (injected by Snakemake)
i = sm.input
sph = (i.a, i.b, i.c)
files = {"sph_paper": (*sph, i.fit_paper), "sph_physical": (*sph, i.fit_physical),
         "two_scale": (i.two_a, i.two_b, i.two_c, i.two_fit)}
if "nozzle_a" in i.keys():
    files["two_scale_nozzle"] = (i.nozzle_a, i.nozzle_b, i.nozzle_c, i.nozzle_fit)
table = evaluate_models(files)
if "uncertainty" in i.keys():   # the two-scale column's bootstrap draws
    table = with_fractions(table, claim_fractions(i.uncertainty))
write_claims(table, sm.output.csv, sm.output.rst)
