"""Training: intra-modal pre-training, then cross-modal learning (`bodyformer train`). The loop is
`trainer.Trainer`, its settings `config.TrainConfig`, its files `checkpoint`."""
