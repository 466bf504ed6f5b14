def j_nobody_around_yellow_not_beep():
    """Three slower yellow flashes by hand (the room is empty)."""
    for i in range(3):
        set_light(color="yellow", duration=0.5)
        wait(seconds=1.0)
