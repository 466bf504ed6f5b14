def b_beep_five_one_second(times: int = 4, period: float = 1.0):
    """Beep a second apart (wrong: four beeps, not five)."""
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=period)
