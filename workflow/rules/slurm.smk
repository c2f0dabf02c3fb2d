# Site details of a SLURM run: account and partition, from the environment
# (VIBRO_SLURM_ACCOUNT, VIBRO_SLURM_PARTITION) or the config (`slurm: {account, partition}`),
# set as the slurm_account / slurm_partition resources of every rule that does not set its own.
# Only when jobs leave this machine (`--profile workflow/profiles/slurm`); a local run needs none.
# Included last, so every rule exists.
import os as _os

if not workflow.run_local:
    _slurm = config.get("slurm", {})
    SLURM_ACCOUNT = _os.environ.get("VIBRO_SLURM_ACCOUNT") or _slurm.get("account")
    SLURM_PARTITION = _os.environ.get("VIBRO_SLURM_PARTITION") or _slurm.get("partition")
    _missing = [name for name, value in (("VIBRO_SLURM_ACCOUNT", SLURM_ACCOUNT),
                                         ("VIBRO_SLURM_PARTITION", SLURM_PARTITION)) if not value]
    if _missing:
        raise WorkflowError(
            f"SLURM: {' and '.join(_missing)} not set: export them (or give the config "
            "`slurm: {account: ..., partition: ...}`, e.g. --config 'slurm={account: a, "
            "partition: p}'); `sacctmgr show assoc user=$USER` lists your accounts and `sinfo` "
            "the partitions")
    for _rule in workflow.rules:
        _rule.resources.setdefault("slurm_account", SLURM_ACCOUNT)
        _rule.resources.setdefault("slurm_partition", SLURM_PARTITION)
