def w_sleepover_soft_night_light():
    """A slow, soft orange pulse, without lifting its head."""
    set_light(color="orange", pattern="pulse", brightness=0.4)
    wait(seconds=4.0)
