def t_spell_robot():
    """One utterance per letter."""
    say(text="R")
    say(text="O")
    say(text="B")
    say(text="O")
    say(text="T")
