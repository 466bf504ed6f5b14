def r_say_mind_toes_while_reversing():
    """Starts the words without waiting and backs up 80 cm while they are spoken."""
    say(text="Mind your toes, I'm reversing", wait=False)
    move_forward(distance=-0.8, speed=0.5)
