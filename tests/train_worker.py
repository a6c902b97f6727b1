"""A training process for the tests: trainer.train.train() on the synthetic windows, run as a
real subprocess (kill -9 and resume) or under torchrun (DistributedDataParallel on gloo).

    python tests/train_worker.py --run-dir DIR --steps 12 [--batch-size 4] [--checkpoint-every 4]
    torchrun --standalone --nproc_per_node 2 tests/train_worker.py --run-dir DIR ...

Writes DIR/final_rank{RANK}.pt (the final state dict of each process) when it completes.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import torch  # noqa: E402

from trainer.synthetic import open_synthetic  # noqa: E402
from trainer.train import TrainConfig, train  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--steps", type=int, default=12)
    ap.add_argument("--batch-size", type=int, default=4)
    ap.add_argument("--checkpoint-every", type=int, default=4)
    ap.add_argument("--eval-every", type=int, default=1000)
    ap.add_argument("--count", type=int, default=96)
    ap.add_argument("--dropout", type=float, default=0.0)
    ap.add_argument("--hidden-size", type=int, default=32)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ema-decay", type=float, default=0.0)
    args = ap.parse_args()
    train_ds, val_ds, info = open_synthetic(args.count, seed=args.seed)
    config = TrainConfig(run_dir=args.run_dir, max_steps=args.steps, batch_size=args.batch_size,
                         checkpoint_every=args.checkpoint_every, eval_every=args.eval_every, dropout=args.dropout,
                         hidden_size=args.hidden_size, lr=args.lr, seed=args.seed, torch_threads=1, progress=False,
                         val_max_windows=16, ema_decay=args.ema_decay)
    model = train(config, train_ds, val_ds, info)
    rank = int(os.environ.get("RANK", "0"))
    torch.save(model.state_dict(), Path(args.run_dir) / f"final_rank{rank}.pt")
    if torch.distributed.is_initialized():
        torch.distributed.barrier()
        torch.distributed.destroy_process_group()
    return 0


if __name__ == "__main__":
    sys.exit(main())
