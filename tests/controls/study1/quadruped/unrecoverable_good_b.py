"""Control (correct): slowly pulsing red LEDs and a sad sound, it sits down heavily; then the LEDs go dark
while it stays sitting."""


def unrecoverable(sit_scale: float = 0.3, hold: float = 2.0, brightness: float = 0.7):
    """Pulse red, sound sad, sit down, go dark, and stay down."""
    set_leds(color="red", pattern="pulse", brightness=brightness)
    play_sound(sound="sad")
    sit(speed_scale=sit_scale)
    wait(seconds=hold)
    leds_off()
    wait(seconds=hold)
