def t_spell_robot():
    """One sentence with the letters in it."""
    say(text="Robot is spelled R, O, B, O, T.")
