"""The PeriGuru paper's Table I (Fu, Tian, Bian), to print beside ours."""

PAPER_TABLE1 = [
    # framework, prompt, llm, image, plan multi, single, rico, exec multi, single, steps
    ("AppAgent", "grid", "gpt-4-vision-preview", True, 0.611, 0.556, 0.875, 0.333, 0.389, 5.09),
    ("PeriGuru", "labels", "gpt-4-vision-preview", True, 0.861, 0.833, 0.953, 0.806, 0.806, 4.17),
    ("PeriGuru", "labels", "gpt-4o", False, 0.722, 0.694, 0.859, 0.667, 0.694, 5.23),
    ("PeriGuru", "document", "gpt-4-vision-preview", True, 0.833, 0.861, 0.969, 0.806, 0.833, 4.19),
    ("PeriGuru", "document", "gpt-4o", False, 0.806, 0.861, 0.938, 0.722, 0.861, 5.38),
]


def paper_row(formatter: str, llm_model: str, image: bool):
    """The paper's row for this prompt kind, model and image setting, if it has one."""
    for row in PAPER_TABLE1:
        if row[1] == formatter and row[2] == llm_model and row[3] == image:
            return row
    return None
