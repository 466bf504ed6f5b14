def d_count_to_five_in_beeps():
    """A beep for each number, each said out loud too (wrong: it uses its voice)."""
    for word in ["one", "two", "three", "four", "five"]:
        play_sound(sound="beep")
        say(text=word)
