#include "train_options.h"

#include "commands.h"
#include "lgt/predictor/lgt_options.h"

namespace lgt::cli {

void add_train_options(CLI::App* cmd, TrainArgs& a) {
  auto& o = a.options;
  cmd->add_option("-d,--data", a.data, "dataset folder holding train/ and val/");
  cmd->add_option("--train", a.shards.train,
                  "training shards or folders (instead of <data>/train)");
  cmd->add_option("--val", a.shards.val, "validation shards or folders (instead of <data>/val)");
  cmd->add_option("-o,--out", o.checkpoint, "checkpoint to write (and to --resume from)")
      ->required();
  cmd->add_flag("--resume", o.resume, "continue from --out (weights, optimizer, epoch, clock)");
  cmd->add_option("--init", o.init,
                  "fine-tune: start from this checkpoint's weights and model options (a fresh "
                  "optimizer, epoch count and clock), e.g. the shipped one on your own network");
  cmd->add_option("--epochs", o.epochs,
                  "epochs in total (a resumed run counts the earlier ones); 0 with --init: "
                  "write the checkpoint as --init makes it (new rule profiles or inputs at "
                  "their starting weights), untrained")
      ->capture_default_str();
  cmd->add_option("--max-minutes", o.max_minutes, "training time budget; 0 = none")
      ->capture_default_str();
  cmd->add_option("--batch", o.batch_size, "batch size")->capture_default_str();
  cmd->add_option("--lr", o.lr, "initial learning rate")->capture_default_str();
  cmd->add_option("--lr-final", o.lr_final, "learning rate after the decay step")
      ->capture_default_str();
  cmd->add_option("--lr-decay-at", o.lr_decay_at, "fraction of the run after which lr = --lr-final")
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of initialisation and shuffling")->capture_default_str();
  cmd->add_option("-j,--threads", o.threads, "LibTorch CPU threads")->capture_default_str();
  cmd->add_option("--max-train-samples", a.shards.max_train_samples,
                  "use at most this many training samples (0 = all)");
  cmd->add_option("--keep-fraction", a.shards.keep_fraction,
                  "keep this fraction of the training samples (deterministic per sample)")
      ->capture_default_str();
  cmd->add_option("--max-per-shard", a.shards.max_per_shard,
                  "keep about this many training samples of each shard at most (0 = all), so that\n"
                  "dense runs and busy networks do not outweigh the rest")
      ->capture_default_str();
  cmd->add_option("--max-val-samples", o.max_val_samples, "validation subset size")
      ->capture_default_str();
  cmd->add_option("--log-every", o.log_every, "batches between progress lines")
      ->capture_default_str();
  cmd->add_option("--d-model", o.model.d_model, "model width D")->capture_default_str();
  cmd->add_option("--heads", o.model.heads, "attention heads")->capture_default_str();
  cmd->add_option("--lgt-layers", o.model.lgt_layers, "MapNet LGT layers")->capture_default_str();
  cmd->add_option("--decoder", o.model.decoder,
                  "what the header emits: kinematic (acceleration + curvature integrated from the\n"
                  "current state, within the kinematic limits), bezier (degree-5 curve from the\n"
                  "current state), lane (progress and offset along candidate paths of the lane\n"
                  "graph, the modes the most probable path x profile candidates), direct (the\n"
                  "paper's 60 x 2 coordinates)")
      ->check(CLI::IsMember({"kinematic", "bezier", "lane", "direct"}))
      ->capture_default_str();
  cmd->add_option("--path-sampling", a.path_sampling,
                  "lane decoder: which points of a candidate path its encoder sees: near (dense\n"
                  "near the vehicle, each with the slowest limit around it) or uniform (evenly\n"
                  "spread); with --init it replaces the checkpoint's (default: uniform, or the\n"
                  "checkpoint's)")
      ->check(CLI::IsMember({"near", "uniform"}));
  cmd->add_option("--path-profiles", a.path_profiles,
                  "lane decoder: speed/offset profiles per candidate path; with --init, more than\n"
                  "the checkpoint's adds twins of its profiles, nudged apart (default: 6, or the\n"
                  "checkpoint's)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--rule-profiles", a.rule_profiles,
                  "lane decoder: per candidate path, this many more candidates (0-4) driven by\n"
                  "SUMO's car-following rule (the vehicle's speed factor, the limits, lights and\n"
                  "leader on the path), each with a learned confidence; with --init, a checkpoint\n"
                  "without them gets them, starting at 10 % of each path's probability (default:\n"
                  "0, or the checkpoint's)")
      ->check(CLI::Range(0, 4));
  cmd->add_option("--traffic-ahead", a.traffic_ahead,
                  "lane decoder: whether the path encoder reads the traffic ahead on each path\n"
                  "(vehicles and the slowest speed per stretch, up to 300 m); with --init, on\n"
                  "gives a checkpoint without it the input, starting from zero weights (default:\n"
                  "off, or the checkpoint's; predictor/README.md has what it measured)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--junction-priority", a.junction_priority,
                  "lane decoder: whether the path encoder reads the distance to the first\n"
                  "junction ahead where the path must give way (a minor road, right before left,\n"
                  "a stop sign); with --init, on gives a checkpoint without it the input, from\n"
                  "zero weights (default: off, or the checkpoint's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--rule-leader-trend", a.rule_leader_trend,
                  "rule profiles: whether the rule's leader keeps the speed change of its last\n"
                  "second (braking to a stop, speeding up) instead of its speed; with --init it\n"
                  "replaces the checkpoint's, on or off (no new weights; default: on, or the\n"
                  "checkpoint's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--cls-loss", o.loss.cls_loss,
                  "confidence loss: ce (cross-entropy against the best mode) or margin (the "
                  "paper's)")
      ->check(CLI::IsMember({"ce", "margin"}))
      ->capture_default_str();
  cmd->add_option("--margin", o.loss.cls_margin, "epsilon of the max-margin classification loss")
      ->capture_default_str();
  cmd->add_option("--turn-weight", o.loss.turn_weight,
                  "a sample whose true future turns by more than 45 degrees counts this many "
                  "times (regression, goal and ce terms)")
      ->check(finite_in(0.01, 100.0))
      ->capture_default_str();
  cmd->add_flag("--no-rpe-bias", a.no_rpe_bias, "ablation: LGT without B (plain QK^T)");
  cmd->add_flag("--no-spd", a.no_spd, "ablation: LGT without D_inter / D_outer");
  cmd->add_flag("--no-local-attention", a.no_local, "ablation: global attention in A2L, L2A, A2A");
  auto& d = o.distributed;
  const auto group = "Data-parallel (docs/cluster.md)";
  cmd->add_option("--world-size", d.world_size,
                  "ranks of a data-parallel training (c10d, Gloo): each trains on its share of "
                  "the shards, gradients are averaged every step, rank 0 validates and saves")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--rank", d.rank, "this process's rank, 0 .. world size - 1")
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--master", d.master, "rank 0's HOST:PORT, where the ranks meet")
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--ranks", a.launch_ranks,
                  "start this many ranks here (each with this command line, -j threads each), "
                  "on a free loopback port; rank 0 prints, rank r logs to <out>.rank<r>.log")
      ->check(CLI::Range(2, 64))
      ->group(group);
}

}  // namespace lgt::cli
