# The two-scale model (docs/two-scale.md): SPH grain impacts (impact library) and the
# AWJ runs' grain arrivals (footprints) carried to the experiment's times by the
# surface-evolution equation, with eta calibrated to one datum (conf/process).


def impact_config(run):
    """An impact run's config: the pipeline's library or, only when asked, the study's."""
    return IMPACT["runs"][run] if run in IMPACT["runs"] else TWO_SCALE_STUDY()["runs"][run]


def two_scale_profiles(case):
    return [f"{TWO}/cases/{case}/runs/{run}/profiles.nc" for run in case_runs(case)]


rule impact_setup:
    output:
        f"{IMPACTS}/{{run}}/config.yaml",
    params:
        resolved=lambda w: json.dumps(impact_config(w.run), sort_keys=True),
    log:
        f"{IMPACTS}/logs/setup/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/setup.py"


rule impact_run:
    input:
        config=f"{IMPACTS}/{{run}}/config.yaml",
        code=IMPACT_CODE,
    output:
        run=f"{IMPACTS}/{{run}}/run.json",
        particles=f"{IMPACTS}/{{run}}/particles.h5",
        xdmf=f"{IMPACTS}/{{run}}/particles.xdmf",
    params:
        outdir=lambda w: f"{IMPACTS}/{w.run}",
    threads: 1   # small runs: two at a time use both cores better than one on two threads
    resources:
        **run_resources(impact_config),
    log:
        f"{IMPACTS}/logs/run/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    shell:
        "NUMBA_NUM_THREADS={threads} awjpipe-simulate {input.config} {params.outdir} > {log} 2>&1"


rule impact_table:
    input:
        runs=[f"{IMPACTS}/{p['run_id']}/run.json" for p in IMPACT["points"]],
        code=TWO_SCALE_CODE,
    output:
        f"{TWO}/impact_table.nc",
        f"{TWO}/impact_table.timing.json",
    params:
        points=IMPACT["points"],
        settings=IMPACT["settings"],
    log:
        f"{TWO}/logs/impact_table.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/impact_table.py"


rule footprint:
    input:
        run=f"{OUT}/runs/{{run}}/run.json",
        config=f"{OUT}/runs/{{run}}/config.yaml",
        code=TWO_SCALE_CODE,
    output:
        f"{TWO}/footprints/{{run}}.nc",
    params:
        footprint=PROCESS["footprint"],
    log:
        f"{TWO}/logs/footprint/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/footprint.py"


rule calibrate:
    input:
        footprints=lambda w: [f"{TWO}/footprints/{run}.nc"
                              for run in case_runs(PROCESS["calibration"]["case"])],
        table=f"{TWO}/impact_table.nc",
        code=TWO_SCALE_CODE,
    output:
        f"{TWO}/calibration.json",
    params:
        process=PROCESS,
        fidelity=PROCESS_CELLS,
        analysis=ANALYSIS,
    log:
        f"{TWO}/logs/calibrate.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/calibrate.py"


rule evolve:
    input:
        footprint=f"{TWO}/footprints/{{run}}.nc",
        table=f"{TWO}/impact_table.nc",
        calibration=f"{TWO}/calibration.json",
        code=TWO_SCALE_CODE,
    output:
        f"{TWO}/cases/{{case}}/runs/{{run}}/profiles.nc",
        f"{TWO}/cases/{{case}}/runs/{{run}}/profiles.csv",
        f"{TWO}/cases/{{case}}/runs/{{run}}/profiles.timing.json",
    params:
        process=PROCESS,
        fidelity=PROCESS_CELLS,
        analysis=ANALYSIS,
    log:
        f"{TWO}/logs/evolve/{{case}}_{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/evolve.py"


rule two_scale_scale:
    input:
        profiles=lambda w: two_scale_profiles(w.case),
        code=ANALYSIS_CODE,
    output:
        f"{TWO}/cases/{{case}}/scaled.nc",
        f"{TWO}/cases/{{case}}/summary.csv",
    log:
        f"{TWO}/logs/scale/{{case}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/scale.py"


rule two_scale_erosion_fit:
    input:
        profiles=two_scale_profiles("B"),
        analysis="conf/analysis/default.yaml",
        code=ANALYSIS_CODE,
    output:
        f"{TWO}/analysis/erosion_fit.nc",
        f"{TWO}/analysis/erosion_fit.csv",
    params:
        analysis=ANALYSIS,
        criterion="two_scale",
    log:
        f"{TWO}/logs/erosion_fit.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/erosion_fit.py"


rule two_scale_summary:
    input:
        calibration=f"{TWO}/calibration.json",
        table=f"{TWO}/impact_table.nc",
        two_b=f"{TWO}/cases/B/scaled.nc",
        sph_b=f"{OUT}/cases/B/scaled.nc",
        two_fit=f"{TWO}/analysis/erosion_fit.nc",
        sph_fit=f"{OUT}/analysis/physical/erosion_fit.nc",
        profiles=two_scale_profiles("B") + two_scale_profiles("A") + two_scale_profiles("C"),
        timings=[timing_path(p) for case in "BAC" for p in two_scale_profiles(case)],
        code=TWO_SCALE_CODE,
    output:
        report(f"{TWO}/summary.csv", caption="../report/two_scale_summary.rst",
               category="0. Paper conclusions"),
    params:
        window=ANALYSIS["rate_window"],
    log:
        f"{TWO}/logs/summary.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/two_scale_summary.py"


rule impact_library_figure:
    input:
        data=f"{TWO}/impact_table.nc",
        code=PLOT_CODE,
    output:
        report(f"{OUT}/figures/impact_library.png", caption="../report/impact_library.rst",
               category="Two-scale model"),
    params:
        figure="impact_library",
        args={},
    log:
        f"{OUT}/logs/figures/impact_library.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/figure.py"
