"""Control (correct): red blinking LEDs and a confused sound while the body twists away and bows; then the
LEDs go off and it comes back to a normal stance (no green)."""


def recoverable(twist: float = 0.4, bow: float = 0.25, regret: float = 1.5):
    """Blink red with a confused sound, twist away with a bow, hold, then LEDs off and back to standing."""
    set_leds(color="red", pattern="blink", brightness=1.0)
    play_sound(sound="confused")
    set_body_pose(yaw=twist, pitch=bow, speed_scale=0.5)
    wait(seconds=regret)
    leds_off()
    stand(speed_scale=0.5)
    wait(seconds=0.5)
