def b_doors_quote_no_light(text: str = "The doors close in two minutes."):
    """Say the sentence exactly; nothing else."""
    say(text=text)
