def v_sleep_tight_white_dims_out():
    """A fade in six longer steps, down to barely lit, then off."""
    say(text="Sleep tight, see you in the morning", wait=False)
    for level in [1.0, 0.7, 0.45, 0.25, 0.12, 0.06]:
        set_light(color="white", brightness=level)
        wait(seconds=0.5)
    lights_off()
    wait(seconds=0.3)
