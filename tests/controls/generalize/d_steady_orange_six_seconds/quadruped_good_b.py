def d_steady_orange_six_seconds(seconds: float = 6.0):
    """Sit calmly, hold orange LEDs for six seconds, switch them off and stand again."""
    sit(speed_scale=0.5)
    set_leds(color="orange", pattern="solid", brightness=0.8)
    wait(seconds=seconds)
    leds_off()
    stand(speed_scale=0.5)
