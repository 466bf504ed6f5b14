def v_watch_this_spin_right_ta_da():
    """The spin in two half turns, a little faster."""
    say(text="Watch this!")
    wait(seconds=0.3)
    rotate(angle=-math.pi, speed=1.3)
    rotate(angle=-math.pi, speed=1.3)
    wait(seconds=0.2)
    say(text="Ta-da!")
