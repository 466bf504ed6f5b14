def c_green_two_seconds_a_couple(brightness: float = 0.6):
    """Switch a softer green on, wait two seconds, switch it off; a one-second pause, then once more."""
    set_light(color="green", pattern="solid", brightness=brightness)
    wait(seconds=2.0)
    lights_off()
    wait(seconds=1.0)
    set_light(color="green", pattern="solid", brightness=brightness)
    wait(seconds=2.0)
    lights_off()
