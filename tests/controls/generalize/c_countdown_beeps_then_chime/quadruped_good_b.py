def c_countdown_beeps_then_chime(gap: float = 0.5):
    """Three beeps with half a second of silence after each (and a white blink), then the chime in green."""
    for i in range(3):
        play_sound(sound="beep")
        set_leds(color="white", pattern="solid", brightness=0.5, duration=0.3)
        wait(seconds=0.3 + gap)
    play_sound(sound="chime")
    set_leds(color="green", pattern="solid", duration=0.8)
    wait(seconds=0.8)
