def r_say_mind_toes_while_reversing():
    """Says it and only then backs up (wrong: one after the other, not while)."""
    say(text="Mind your toes, I'm reversing")
    move_forward(distance=-0.8)
