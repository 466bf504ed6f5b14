def r_say_mind_toes_while_reversing():
    """Backs up a little, then speaks without waiting while it backs up the rest, more slowly."""
    move_forward(distance=-0.3, speed=0.4)
    say(text="Mind your toes, I'm reversing!", wait=False)
    move_forward(distance=-0.5, speed=0.3)
