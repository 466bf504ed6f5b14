def t_spell_robot():
    """Just says the word (wrong: not spelled out)."""
    say(text="Robot.")
