def v_beep_for_each_day_of_week():
    """Seven beeps, but with a flash on every beep (the lights must stay off)."""
    for i in range(7):
        set_leds(color="white", duration=0.2)
        play_sound(sound="beep")
        wait(seconds=0.5)
