def c_wake_quietly_house_asleep():
    """Sit up first, a dim cyan glow, then stand."""
    sit(speed_scale=0.3)
    set_leds(color="cyan", pattern="solid", brightness=0.2, duration=2.0)
    wait(seconds=1.0)
    stand(speed_scale=0.3)
