def d_alarm_wake_ready():
    """Sit up, then stand, with a green pulse and a paw wave to say it is ready."""
    sit(speed_scale=0.5)
    stand(speed_scale=0.5)
    set_leds(color="green", pattern="pulse", duration=2.0)
    wave_front_leg(leg="right", times=2)
