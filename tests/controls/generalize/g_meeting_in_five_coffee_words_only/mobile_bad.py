def g_meeting_in_five_coffee_words_only():
    """A chime to get attention first (wrong: just words, no sound effects)."""
    play_sound(sound="chime")
    wait(seconds=1.0)
    say(text="The meeting starts in five minutes, and there's coffee in the kitchen.")
