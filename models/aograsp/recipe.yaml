# The training recipe of the AO-Grasp point predictor (`python -m aograsp_drake.train recipe
# --data DIR --out RUN`; README.md in this folder). Every phase is one `train` run from the step
# budget below; settings are TrainConfig fields (aograsp_drake/learning/train.py). Validation
# is on the val split only, every val_every_steps steps: RUN/pointscore.pt is the fine-tuning
# phase's best.pt by val average precision, so the test categories decide nothing.
seed: 0
phases:
  # Siamese hardest-contrastive pre-training of the backbone on pairs of views of one state
  # (the paper's |Z| = 64, |N| = 10, m_p = 0.1, m_n = 1.4), 16 view pairs a step.
  - name: pretrain
    mode: pretrain
    steps: 150
    settings:
      batch_size: 16
      lr: 1.0e-3
      warmup_steps: 5
      eval_splits: [val]
      val_every_steps: 50
      val_max_clouds: 64
  # Fine-tuning from the pre-trained backbone with the settings the shipped model's last stage
  # found (models/aograsp/README.md, "History"): L_MSE alone, weighted 100; closed states drawn
  # 12x as often as open ones; states with fewer than 10 successful trials (recessed or no
  # handle, part at its limit) never drawn; every category drawn equally often.
  - name: finetune
    mode: finetune
    init: pretrain
    steps: 2500
    settings:
      batch_size: 8
      lr: 1.0e-3
      warmup_steps: 20
      lr_schedule: cosine
      lr_final_fraction: 0.05
      contrastive: false
      mse_weight: 100.0
      closed_weight: 12.0
      min_state_positives: 10
      balance_categories: true
      eval_splits: [val]
      val_every_steps: 250
      val_max_clouds: 128
