def e_green_yellow_red_then_off():
    """Each colour with its own one-second duration, the next after it has gone out."""
    for c in ["green", "yellow", "red"]:
        set_light(color=c, pattern="solid", brightness=0.8, duration=1.2)
        wait(seconds=1.4)
