def m_walks_past_without_stopping_stay_dark():
    """Waits out the pass without reacting."""
    wait(seconds=8.0)
