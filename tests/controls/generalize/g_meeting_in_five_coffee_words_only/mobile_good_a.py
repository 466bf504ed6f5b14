def g_meeting_in_five_coffee_words_only():
    """One announcement with both facts."""
    say(text="Attention everyone: the meeting starts in five minutes, and there's coffee in the kitchen.")
