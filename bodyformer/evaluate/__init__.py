"""Evaluation on a corpus's test split (paper sec. 4): MAJE, FGD, velocity per speaking mode,
diversity and semantic gesture accuracy, for the model, its ablations and the baselines.

`generators.MotionGenerator` is the one interface every evaluated system goes through;
`pipeline.run_evaluation` runs everything and `report.write_report` writes REPORT.md.
"""
