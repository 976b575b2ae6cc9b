# Speed against error: `snakemake speed_vs_error [--config study=conf/study/<name>.yaml]`
# (the plan, STUDY(), is in common.smk).
rule speed_vs_error:
    input:
        f"{STUDY_OUT}/table.csv",
        f"{STUDY_OUT}/speed_vs_error.png",
        f"{STUDY_OUT}/convergence.png",
        f"{STUDY_OUT}/two_scale_speed_vs_error.png",
        lambda w: error_budget_targets(),


# V(alpha)'s error budget (the study's two_scale.error_budget): `snakemake error_budget`
rule error_budget:
    input:
        lambda w: error_budget_targets(),


rule study_setup:
    output:
        f"{STUDY_OUT}/configs/{{run}}.yaml",
    params:
        schema=CONFIG_SCHEMA,   # a new layout of config.yaml reruns the setups
        resolved=lambda w: json.dumps(STUDY()["runs"][w.run], sort_keys=True),
    log:
        f"{STUDY_OUT}/logs/setup/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/setup.py"


rule study_run:
    input:
        config=f"{STUDY_OUT}/configs/{{run}}.yaml",
        code=AWJ_CODE,
    output:
        directory(f"{STUDY_OUT}/runs/{{run}}"),
    threads: 2
    resources:
        **run_resources(lambda run: STUDY()["runs"][run]),
    log:
        f"{STUDY_OUT}/logs/run/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    shell:
        # a run the guards stop is a result of the study (stopped.json), not a failure
        "NUMBA_NUM_THREADS={threads} awjpipe-simulate --record-stop {input.config} {output} "
        "> {log} 2>&1"


rule study_point:
    input:
        rundir=f"{STUDY_OUT}/runs/{{run}}",
        analysis="conf/analysis/default.yaml",
        code=ANALYSIS_CODE + ["src/awjpipe/analysis/speed_vs_error.py"],
    output:
        point=f"{STUDY_OUT}/points/{{run}}.json",
        profiles=directory(f"{STUDY_OUT}/points/profiles/{{run}}"),
    params:
        analysis=ANALYSIS,
    log:
        f"{STUDY_OUT}/logs/point/{{run}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_point.py"


rule study_verify:
    input:
        code=study_check_code,
    output:
        f"{STUDY_OUT}/verification/{{check}}/metrics.json",
    params:
        overrides=lambda w: STUDY()["verification"][w.check]["overrides"],
    threads: 2
    log:
        f"{STUDY_OUT}/logs/verify/{{check}}.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_verify.py"


rule study_table:
    input:
        points=study_points,
        verification=study_checks,
        study=STUDY_FILE,
        fidelities=sorted(glob.glob("conf/fidelity/*.yaml")),
        analysis="conf/analysis/default.yaml",
        code="src/awjpipe/analysis/speed_vs_error.py",
    output:
        csv=report(f"{STUDY_OUT}/table.csv", caption="../report/speed_vs_error_table.rst",
                   category="Speed vs error"),
        nc=f"{STUDY_OUT}/table.nc",
        reductions=report(f"{STUDY_OUT}/reductions.csv",
                          caption="../report/reductions.rst", category="Speed vs error"),
        summary=report(f"{STUDY_OUT}/summary.csv", caption="../report/study_summary.rst",
                       category="Speed vs error"),
    params:
        analysis=ANALYSIS,
    log:
        f"{STUDY_OUT}/logs/table.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_table.py"


rule study_figure:
    input:
        data=f"{STUDY_OUT}/table.csv",
        code=PLOT_CODE,
    output:
        report(f"{STUDY_OUT}/speed_vs_error.png", caption="../report/speed_vs_error.rst",
               category="Speed vs error"),
    params:
        figure="speed_vs_error",
        args={},
    log:
        f"{STUDY_OUT}/logs/figure.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/figure.py"


rule study_convergence_figure:
    input:
        data=f"{STUDY_OUT}/table.csv",
        code=PLOT_CODE,
    output:
        report(f"{STUDY_OUT}/convergence.png", caption="../report/convergence.rst",
               category="Speed vs error"),
    params:
        figure="convergence",
        args={},
    log:
        f"{STUDY_OUT}/logs/convergence_figure.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/figure.py"


# The two-scale model's numerics (the study's `two_scale` key): each variant is the
# whole chain on case B, from an impact library at its grain resolution through the
# calibration to the pits on its cells and step, on the standard pipeline's footprints.
rule study_two_scale_table:
    input:
        runs=lambda w: [f"{ROOT}/impacts/{p['run_id']}/run.json"
                        for p in TWO_SCALE_STUDY()["variants"][w.variant]["points"]],
        code=TWO_SCALE_CODE,
    output:
        f"{STUDY_OUT}/two_scale/{{variant}}/impact_table.nc",
        f"{STUDY_OUT}/two_scale/{{variant}}/impact_table.timing.json",
    params:
        points=lambda w: TWO_SCALE_STUDY()["variants"][w.variant]["points"],
        settings=lambda w: TWO_SCALE_STUDY()["variants"][w.variant]["settings"],
    log:
        f"{STUDY_OUT}/logs/two_scale/{{variant}}_table.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/impact_table.py"


rule study_two_scale_point:
    input:
        table=f"{STUDY_OUT}/two_scale/{{variant}}/impact_table.nc",
        table_timing=f"{STUDY_OUT}/two_scale/{{variant}}/impact_table.timing.json",
        footprints=two_scale_study_footprints,
        study=STUDY_FILE,
        code=TWO_SCALE_CODE,
    output:
        f"{STUDY_OUT}/two_scale/{{variant}}/point.json",
    params:
        variant=lambda w: TWO_SCALE_STUDY()["variants"][w.variant],
    log:
        f"{STUDY_OUT}/logs/two_scale/{{variant}}_point.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_two_scale_point.py"


rule study_two_scale_summary:
    input:
        points=lambda w: [f"{STUDY_OUT}/two_scale/{v}/point.json"
                          for v in TWO_SCALE_STUDY()["variants"]],
        study=STUDY_FILE,
        code="src/awjpipe/twoscale/study.py",
    output:
        csv=report(f"{STUDY_OUT}/two_scale_table.csv", caption="../report/two_scale_study.rst",
                   category="Speed vs error"),
    params:
        settings=lambda w: TWO_SCALE_STUDY()["settings"],
    log:
        f"{STUDY_OUT}/logs/two_scale/summary.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_two_scale_summary.py"


rule study_two_scale_figure:
    input:
        data=f"{STUDY_OUT}/two_scale_table.csv",
        code=PLOT_CODE,
    output:
        report(f"{STUDY_OUT}/two_scale_speed_vs_error.png",
               caption="../report/two_scale_study.rst", category="Speed vs error"),
    params:
        figure="two_scale_speed_vs_error",
        args={},
    log:
        f"{STUDY_OUT}/logs/two_scale/figure.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/figure.py"


rule study_error_budget:
    input:
        runs=lambda w: [f"{IMPACTS}/{p['run_id']}/run.json"
                        for p in TWO_SCALE_STUDY()["error_budget"]["points"]],
        code="src/awjpipe/twoscale/error_budget.py",
    output:
        report(f"{STUDY_OUT}/error_budget.csv", caption="../report/error_budget.rst",
               category="Speed vs error"),
    params:
        points=lambda w: TWO_SCALE_STUDY()["error_budget"]["points"],
        settings=lambda w: TWO_SCALE_STUDY()["error_budget"]["settings"],
    log:
        f"{STUDY_OUT}/logs/error_budget.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/error_budget.py"


rule study_verdicts:
    input:
        table=f"{STUDY_OUT}/two_scale/{{variant}}/impact_table.nc",
        footprints=lambda w: study_case_footprints(),
        calibration=f"{ROOT}/{STUDY_FIDELITY()}/two_scale/calibration.json",
        code=TWO_SCALE_CODE + ANALYSIS_CODE + ["src/awjpipe/analysis/claims.py"],
    output:
        f"{STUDY_OUT}/two_scale/{{variant}}/verdicts.csv",
        f"{STUDY_OUT}/two_scale/{{variant}}/verdicts.timing.json",
    params:
        variant=lambda w: TWO_SCALE_STUDY()["variants"][w.variant],
        fidelity=STUDY_FIDELITY(),
        case_runs=lambda w: study_case_runs(),
    log:
        f"{STUDY_OUT}/logs/two_scale/{{variant}}_verdicts.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/study_verdicts.py"


rule study_error_budget_verdicts:
    input:
        draws=lambda w: [f"{STUDY_OUT}/two_scale/{v}/verdicts.csv"
                         for v in error_budget_choices().values()],
        code="src/awjpipe/twoscale/error_budget.py",
    output:
        report(f"{STUDY_OUT}/error_budget_verdicts.csv",
               caption="../report/error_budget_verdicts.rst", category="Speed vs error"),
    params:
        choices=lambda w: list(error_budget_choices()),
    log:
        f"{STUDY_OUT}/logs/error_budget_verdicts.log",
    conda:
        "../envs/awjpipe.yaml"
    script:
        "../scripts/error_budget_verdicts.py"
