def b_beep_five_one_second(times: int = 5):
    """Five beeps in quick succession (wrong: not a second apart)."""
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=0.35)
