def d_count_to_five_in_beeps(count: int = 5, gap: float = 0.8):
    """Five beeps in a steady rhythm."""
    for i in range(count):
        play_sound(sound="beep")
        wait(seconds=gap)
